#!/usr/bin/env python3
"""Checks what `cargo run --release` wrote: every file of the main job, and every
scenario of out/metrics.json reached with zero collisions."""
import json
import os
import sys

out = sys.argv[1] if len(sys.argv) > 1 else "out"
figs = [f"fig{n}" for n in range(15, 21)]
need = [f"{f}.svg" for f in figs] + ["metrics.json", "report.html", "fmu/Robot.ssp"] + [
    f"fmu/{m}.fmu" for m in ["Robot", "Formation", "Kinematics", "DistanceSensor",
                              "PositionDirection", "FuzzyController"]]
missing = [p for p in need if not os.path.isfile(os.path.join(out, p))]
if missing:
    sys.exit(f"check_out: missing in {out}/: {', '.join(missing)}")
metrics = json.load(open(os.path.join(out, "metrics.json")))
names = [m["name"] for m in metrics]
if names != figs:
    sys.exit(f"check_out: metrics.json has {names}, expected {figs}")
bad = [m["name"] for m in metrics
       if not m["reached"] or any(r["collisions"] for r in m["robots"])]
if bad:
    sys.exit(f"check_out: not reached or with collisions: {', '.join(bad)}")
print(f"check_out: {len(need)} files present, {len(metrics)} scenarios reached with 0 collisions")
