"""Robot.fmu in fmpy against `wmr simulate --json` of the same scenario.

Usage: python robot_vs_simulate.py Robot.fmu SCENARIO.toml SIMULATE.json

Runs fmpy.simulate_fmu with the scenario's start, target and obstacles as start
values, for exactly as many steps of dt as the native run took, and requires the
same final position within 1e-6 cm (and the same collision count).
"""
import json
import math
import sys
import tomllib

import fmpy

TOL_CM = 1e-6


def main(fmu, scenario_path, json_path):
    with open(scenario_path, "rb") as f:
        sc = tomllib.load(f)
    with open(json_path) as f:
        native = json.load(f)
    if sc.get("params") or any(r.get("params") or r.get("follow") for r in sc["robots"]):
        print(f"{scenario_path}: parameter overrides/followers are not mapped by this test")
        return 1
    if len(sc["robots"]) != 1:
        print(f"{scenario_path}: Robot.fmu runs single-robot scenarios only")
        return 1
    dt = sc["dt"]
    x0, y0, th0 = sc["robots"][0]["start"]
    obstacles = "; ".join(" ".join(repr(float(v)) for v in seg) for seg in sc.get("obstacles", []))
    steps = round(native["time_s"] / dt)
    start_values = {
        "x0": float(x0), "y0": float(y0), "theta0": math.radians(th0),
        "target_x": float(sc["target"][0]), "target_y": float(sc["target"][1]),
        "obstacles": obstacles,
    }
    res = fmpy.simulate_fmu(fmu, stop_time=steps * dt, output_interval=dt, start_values=start_values)
    last = res[-1]
    want = native["robots"][0]
    fx, fy = want["final"]["x"], want["final"]["y"]
    err = math.hypot(last["x"] - fx, last["y"] - fy)
    print(f"{sc['name']}: {steps} steps of {dt} s; native final ({fx:.9f}, {fy:.9f}), "
          f"FMU final ({last['x']:.9f}, {last['y']:.9f}), |diff| = {err:.3e} cm; "
          f"collisions native {want['collisions']} FMU {int(last['collisions'])}; "
          f"arrived {bool(last['arrived'])} (native reached {want['reached']})")
    ok = len(res) == steps + 1 and err <= TOL_CM and int(last["collisions"]) == want["collisions"]
    if want["reached"]:
        ok = ok and bool(last["arrived"])
    print("1 passed, 0 failed" if ok else "0 passed, 1 failed")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
