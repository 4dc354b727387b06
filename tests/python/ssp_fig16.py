"""Robot.ssp (Kinematics + DistanceSensor + PositionDirection + FuzzyController)
in fmpy's SSP runner against Robot.fmu on fig 16.

Usage: python ssp_fig16.py Robot.ssp Robot.fmu SCENARIO.toml

Requires: the coupled system gets within 5 cm of the target with no collision
(body radius 5 cm against every segment, at every step), and its path stays
within PATH_TOL_CM of Robot.fmu's (Hausdorff distance, both ways), arriving
within ARRIVAL_TOL_S of it. Why these tolerances: docs/fmu.md, "Coupling".
"""
import math
import sys
import tomllib

import numpy as np
import fmpy
from fmpy.ssp.simulation import simulate_ssp

STEP = 0.05
STOP = 120.0
RADIUS = 5.0
PATH_TOL_CM = 5.0
ARRIVAL_TOL_S = 1.0


def seg_dist(p, s):
    ax, ay, bx, by = s
    dx, dy = bx - ax, by - ay
    L2 = dx * dx + dy * dy
    t = np.clip(((p[:, 0] - ax) * dx + (p[:, 1] - ay) * dy) / L2, 0.0, 1.0)
    return np.hypot(p[:, 0] - (ax + t * dx), p[:, 1] - (ay + t * dy))


def hausdorff(a, b):
    d = np.sqrt(((a[:, None, :] - b[None, :, :]) ** 2).sum(-1))
    return max(d.min(1).max(), d.min(0).max())


def main(ssp, fmu, scenario):
    with open(scenario, "rb") as f:
        sc = tomllib.load(f)
    tx, ty = sc["target"]
    # The target reaches PositionDirection through the system inputs, which
    # fmpy feeds only from `input=` (else 0.0).
    r = simulate_ssp(ssp, stop_time=STOP, step_size=STEP,
                     input={"target_x": lambda t: tx, "target_y": lambda t: ty})
    # Rows carry the step's start time but hold end-of-step values.
    q = np.stack([r["kinematics.x"], r["kinematics.y"]], 1)
    q = np.vstack([[0.0, 0.0], q])
    t_q = np.concatenate([[0.0], r["time"] + STEP])
    rb = fmpy.simulate_fmu(fmu, stop_time=STOP, output_interval=STEP)
    p = np.stack([rb["x"], rb["y"]], 1)
    clearance = min(seg_dist(q, s).min() for s in sc["obstacles"]) - RADIUS
    dq = np.hypot(q[:, 0] - tx, q[:, 1] - ty)
    dp = np.hypot(p[:, 0] - tx, p[:, 1] - ty)
    arrived_q = t_q[np.argmax(dq <= 5.0)] if (dq <= 5.0).any() else None
    arrived_p = rb["time"][np.argmax(dp <= 5.0)] if (dp <= 5.0).any() else None
    # Compare the paths up to arrival (after it both robots sit at the target).
    kq = np.argmax(dq <= 5.0) + 1 if arrived_q is not None else len(q)
    kp = np.argmax(dp <= 5.0) + 1 if arrived_p is not None else len(p)
    dev = hausdorff(q[:kq], p[:kp])
    print(f"SSP: arrived at {arrived_q} s, min clearance {clearance:.2f} cm, final ({q[-1,0]:.3f}, {q[-1,1]:.3f})")
    print(f"Robot.fmu: arrived at {arrived_p} s, final ({p[-1,0]:.3f}, {p[-1,1]:.3f})")
    print(f"path deviation (Hausdorff) {dev:.3f} cm (tolerance {PATH_TOL_CM}), "
          f"arrival difference {abs((arrived_q or 1e9) - (arrived_p or 0)):.3f} s (tolerance {ARRIVAL_TOL_S})")
    ok = (arrived_q is not None and arrived_p is not None and clearance > 0.0
          and dev <= PATH_TOL_CM and abs(arrived_q - arrived_p) <= ARRIVAL_TOL_S)
    print("1 passed, 0 failed" if ok else "0 passed, 1 failed")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
