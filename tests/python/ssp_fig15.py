"""Robot.ssp with the parameter set it carries (resources/Robot.ssv: fig 15's
target and obstacles) in fmpy's SSP runner.

Usage: python ssp_fig15.py Robot.ssp [--stop-time S]

Checks, and prints one line per check and the final state:
- SystemStructure.ssd and resources/Robot.ssv validate against the SSP 1.0
  schemas fmpy ships (fmpy/ssp/schema/, with lxml);
- the system binds resources/Robot.ssv and has the connectors target_x,
  target_y (inputs) and x, y, theta, arrived, collisions (outputs), the Reals
  each with a unit;
- every input of every component FMU is connected;
- simulate_ssp(ssp, stop_time, step_size=0.05, parameter_set=read_ssv(...))
  gets within 5 cm of the target with no collision (body radius 5 cm against
  every obstacle of the set, at every step), and the system outputs arrived
  and collisions (computed by the PositionDirection and DistanceSensor FMUs)
  say the same.

fmpy 0.3.32 applies no String parameters and feeds a system input only from
its `input=` argument (else 0.0). So this script lets set_value also set
Strings (the obstacles) and passes the bound target values as constant inputs.
"""
import argparse
import os
import sys
import zipfile

import numpy as np
from lxml import etree
import fmpy
import fmpy.ssp.simulation as simulation
from fmpy import read_model_description
from fmpy.ssp.ssd import read_ssd, read_ssv

STEP = 0.05
RADIUS = 5.0
REACHED_CM = 5.0
SSV = "resources/Robot.ssv"
SCHEMA = os.path.join(os.path.dirname(fmpy.__file__), "ssp", "schema")


def validate(ssp):
    with zipfile.ZipFile(ssp) as z:
        for member, xsd in [("SystemStructure.ssd", "SystemStructureDescription.xsd"),
                            (SSV, "SystemStructureParameterValues.xsd")]:
            schema = etree.XMLSchema(file=os.path.join(SCHEMA, xsd))
            doc = etree.fromstring(z.read(member))
            if not schema.validate(doc):
                sys.exit(f"{member} does not validate against {xsd}:\n{schema.error_log}")
            print(f"{member}: valid against {xsd}")


def check_structure(ssp):
    ssd = read_ssd(ssp)
    sources = [b.source for b in ssd.system.parameterBindings]
    assert sources == [SSV], f"parameter bindings {sources}"
    kinds = {c.name: c.kind for c in ssd.system.connectors}
    want = {"target_x": "input", "target_y": "input", "x": "output", "y": "output", "theta": "output",
            "arrived": "output", "collisions": "output"}
    for name, kind in want.items():
        assert kinds.get(name) == kind, f"system connector {name}: {kinds.get(name)}, want {kind}"
    with zipfile.ZipFile(ssp) as z:
        ssd_xml = etree.fromstring(z.read("SystemStructure.ssd"))
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
          "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon"}
    for c in ssd_xml.findall("ssd:System/ssd:Connectors/ssd:Connector", ns):
        real = c.find("ssc:Real", ns)
        assert real is None or real.get("unit"), f"system connector {c.get('name')} has no unit"
    ends = {(c.endElement, c.endConnector) for c in ssd.system.connections}
    unzipped = fmpy.extract(ssp)
    for comp in ssd.system.elements:
        md = read_model_description(os.path.join(unzipped, comp.source))
        for v in md.modelVariables:
            if v.causality == "input":
                assert (comp.name, v.name) in ends, f"{comp.name}.{v.name} is not connected"
    print(f"structure: binds {SSV}; system connectors {sorted(kinds)}; every component input connected")


def set_value(component, name, value):
    """fmpy's set_value, plus Strings."""
    variable = component.variables[name]
    if variable.type == "String":
        component.fmu.setString([variable.valueReference], [value])
    else:
        original_set_value(component, name, value)


original_set_value = simulation.set_value


def seg_dist(p, s):
    ax, ay, bx, by = s
    dx, dy = bx - ax, by - ay
    t = np.clip(((p[:, 0] - ax) * dx + (p[:, 1] - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0)
    return np.hypot(p[:, 0] - (ax + t * dx), p[:, 1] - (ay + t * dy))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("ssp")
    ap.add_argument("--stop-time", type=float, default=200.0)
    a = ap.parse_args()
    validate(a.ssp)
    check_structure(a.ssp)
    parameters = read_ssv(a.ssp, resource=SSV)
    values = {p.name: p.value for p in parameters.parameters}
    tx, ty = float(values["target_x"]), float(values["target_y"])
    obstacles = [[float(v) for v in seg.split()] for seg in values["sensor.obstacles"].split(";")]
    simulation.set_value = set_value
    r = simulation.simulate_ssp(a.ssp, stop_time=a.stop_time, step_size=STEP,
                                parameter_set=parameters,
                                input={"target_x": lambda t: tx, "target_y": lambda t: ty})
    # Rows carry the step's start time but hold end-of-step values.
    q = np.vstack([[0.0, 0.0], np.stack([r["x"], r["y"]], 1)])
    t = np.concatenate([[0.0], r["time"] + STEP])
    d = np.hypot(q[:, 0] - tx, q[:, 1] - ty)
    reached = (d <= REACHED_CM).any()
    k = int(np.argmax(d <= REACHED_CM)) + 1 if reached else len(q)
    clearance = min(seg_dist(q[:k], s).min() for s in obstacles) - RADIUS
    print(f"final state at t = {t[-1]:.2f} s: x = {q[-1, 0]:.2f} cm, y = {q[-1, 1]:.2f} cm, "
          f"theta = {r['theta'][-1]:.3f} rad; target ({tx:g}, {ty:g})")
    print(f"arrived (within {REACHED_CM:g} cm) at {t[k - 1]:.2f} s" if reached else "did not arrive")
    print(f"minimum clearance up to arrival {clearance:.2f} cm ({len(obstacles)} obstacles)")
    arrived_out, collisions_out = bool(r["arrived"][-1]), int(r["collisions"][-1])
    print(f"system outputs at the end: arrived = {arrived_out}, collisions = {collisions_out}")
    ok = reached and clearance > 0.0 and arrived_out and collisions_out == 0
    print("1 passed, 0 failed" if ok else "0 passed, 1 failed")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
