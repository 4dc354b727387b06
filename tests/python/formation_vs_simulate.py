"""Formation.fmu in fmpy against `wmr simulate --json` of a formation scenario.

Usage: python formation_vs_simulate.py Formation.fmu SCENARIO.toml SIMULATE.json

Sets every robot's start pose, the followers' slots, the target and the
obstacles as start values (the FMU's robots are leader, follower[1], ... in the
scenario's order), runs as many steps of dt as the native run took and
requires every robot's final position within 1e-6 cm and equal collision counts.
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
    dt = sc["dt"]
    sv = {
        "target_x": float(sc["target"][0]), "target_y": float(sc["target"][1]),
        "obstacles": "; ".join(" ".join(repr(float(v)) for v in s) for s in sc.get("obstacles", [])),
    }
    # The FMU names the robots leader, follower[1], follower[2], ... in scenario order.
    names = {r["name"]: ("leader" if i == 0 else f"follower[{i}]") for i, r in enumerate(sc["robots"])}
    for r in sc["robots"]:
        n = names[r["name"]]
        x, y, th = r["start"]
        sv[f"{n}.x0"], sv[f"{n}.y0"], sv[f"{n}.theta0"] = float(x), float(y), math.radians(th)
        if "offset" in r:
            sv[f"{n}.offset.distance"] = float(r["offset"][0])
            sv[f"{n}.offset.bearing"] = math.radians(r["offset"][1])
    steps = round(native["time_s"] / dt)
    res = fmpy.simulate_fmu(fmu, stop_time=steps * dt, output_interval=dt, start_values=sv)
    last = res[-1]
    ok = len(res) == steps + 1
    for want in native["robots"]:
        n = names[want["name"]]
        err = math.hypot(last[f"{n}.x"] - want["final"]["x"], last[f"{n}.y"] - want["final"]["y"])
        col = int(last[f"{n}.collisions"])
        print(f"{sc['name']} {n}: native final ({want['final']['x']:.9f}, {want['final']['y']:.9f}), "
              f"FMU ({last[f'{n}.x']:.9f}, {last[f'{n}.y']:.9f}), |diff| = {err:.3e} cm, "
              f"collisions {want['collisions']}/{col}")
        ok = ok and err <= TOL_CM and col == want["collisions"]
    modes = sorted(set(int(m) for m in res["follower[1].mode"])) if "follower[1].mode" in res.dtype.names else []
    print(f"follower[1].mode values seen: {modes}; final formation_error {last['formation_error']:.3f} cm")
    print("1 passed, 0 failed" if ok else "0 passed, 1 failed")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
