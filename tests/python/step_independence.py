"""Robot.fmu / Formation.fmu in fmpy at several communication steps.

Usage:
  python step_independence.py robot Robot.fmu fig15.toml
  python step_independence.py formation Formation.fmu fig19.toml [FOLLOWERS]

Runs the scenario (start poses, target, obstacles as start values) with
fmpy.simulate_fmu at output_interval 0.05, 0.1, 0.5 and 1.0 s, multiples of the
FMU's control period (its default, the scenarios' dt of 0.05 s), and requires
bit-identical final positions and arrival_time, arrival and 0 collisions for
every robot. At 0.03 s (not a multiple) it requires every final position within
2 cm. For a formation, FOLLOWERS (default: the scenario's) is the number of
followers of the FMU; the scenario's own followers are only used when their
number matches, otherwise the FMU's default slots are kept.
"""
import math
import sys
import tomllib

import fmpy

MULTIPLES = [0.05, 0.1, 0.5, 1.0]
OFF_GRID = 0.03
OFF_GRID_TOL_CM = 2.0


def start_values(kind, sc, followers):
    sv = {
        "target_x": float(sc["target"][0]), "target_y": float(sc["target"][1]),
        "obstacles": "; ".join(" ".join(repr(float(v)) for v in s) for s in sc.get("obstacles", [])),
    }
    robots = sc["robots"]
    if kind == "robot":
        x, y, th = robots[0]["start"]
        sv.update({"x0": float(x), "y0": float(y), "theta0": math.radians(th)})
        return sv, [""]
    names = ["leader."] + [f"follower[{i}]." for i in range(1, followers + 1)]
    if len(robots) == followers + 1:
        for n, r in zip(names, robots):
            x, y, th = r["start"]
            sv[f"{n}x0"], sv[f"{n}y0"], sv[f"{n}theta0"] = float(x), float(y), math.radians(th)
            if "offset" in r:
                sv[f"{n}offset.distance"] = float(r["offset"][0])
                sv[f"{n}offset.bearing"] = math.radians(r["offset"][1])
    return sv, names


def run(fmu, sv, names, interval, stop):
    res = fmpy.simulate_fmu(fmu, stop_time=stop, output_interval=interval, start_values=sv)
    last = res[-1]
    out = {}
    for n in names:
        out[n] = (float(last[f"{n}x"]), float(last[f"{n}y"]), float(last[f"{n}arrival_time"]),
                  bool(last[f"{n}arrived"]), int(last[f"{n}collisions"]))
    return out


def main(kind, fmu, scenario_path, followers=None):
    with open(scenario_path, "rb") as f:
        sc = tomllib.load(f)
    followers = int(followers) if followers else len(sc["robots"]) - 1
    sv, names = start_values(kind, sc, followers)
    stop = float(sc["t_max"])
    runs = {h: run(fmu, sv, names, h, stop) for h in MULTIPLES + [OFF_GRID]}
    ok = True
    ref = runs[MULTIPLES[0]]
    for h, out in runs.items():
        for n in names:
            x, y, at, arrived, col = out[n]
            rx, ry, rat, _, _ = ref[n]
            label = n.rstrip(".") or "robot"
            print(f"{sc['name']} h = {h} s {label}: final ({x!r}, {y!r}), arrival_time {at!r}, "
                  f"arrived {arrived}, collisions {col}")
            ok = ok and arrived and col == 0
            if h in MULTIPLES:
                ok = ok and (x, y, at) == (rx, ry, rat)
            else:
                err = math.hypot(x - rx, y - ry)
                print(f"  |diff| to h = {MULTIPLES[0]} s: {err:.3e} cm")
                ok = ok and err <= OFF_GRID_TOL_CM
    print("1 passed, 0 failed" if ok else "0 passed, 1 failed")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
