"""`fcl export-fmu` FMUs stepped in fmpy against `fcl eval` on the same inputs.

Usage: python fcl_export_vs_eval.py FCL_EXE OUT_DIR RULES.fcl [RULES.fcl ...]

For each rule file: export it with `fcl export-fmu`, take the input columns of the
`.fld` file next to it (fuzzylite's shipped input rows), evaluate them with
`fcl eval`, then step the FMU once per row in fmpy (set inputs, doStep, get
outputs) and require equal outputs (within 1e-9 relative: `fcl eval` prints 12+
significant digits; NaN must match NaN).
"""
import math
import os
import subprocess
import sys

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

MAX_ROWS = 200


def close(a, b):
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= 1e-9 * max(1.0, abs(a), abs(b))


def fld_inputs(fld_path, names):
    with open(fld_path) as f:
        header = f.readline().split()
        idx = [header.index(n) for n in names]
        rows = []
        for line in f:
            parts = line.split()
            if len(parts) == len(header):
                rows.append([parts[i] for i in idx])
            if len(rows) >= MAX_ROWS:
                break
    return rows


def check(fcl_exe, out_dir, rules):
    stem = os.path.splitext(os.path.basename(rules))[0]
    parent = os.path.basename(os.path.dirname(rules)).replace("-", "_")
    name = f"{parent}_{stem}"
    fmu = os.path.join(out_dir, name + ".fmu")
    r = subprocess.run([fcl_exe, "export-fmu", rules, "-o", fmu], capture_output=True, text=True)
    if r.returncode != 0:
        print(f"FAIL {rules}: fcl export-fmu exit {r.returncode}: {r.stderr}")
        return False
    md = read_model_description(fmu)
    ins = [v for v in md.modelVariables if v.causality == "input"]
    outs = [v for v in md.modelVariables if v.causality == "output"]
    fld = os.path.splitext(rules)[0] + ".fld"
    rows = fld_inputs(fld, [v.name for v in ins])
    table = " ".join(v.name for v in ins) + "\n" + "\n".join(" ".join(r) for r in rows) + "\n"
    ev = subprocess.run([fcl_exe, "eval", rules], input=table, capture_output=True, text=True)
    if ev.returncode != 0:
        print(f"FAIL {rules}: fcl eval exit {ev.returncode}: {ev.stderr}")
        return False
    lines = ev.stdout.split("\n")
    head = lines[0].split()
    want = [[float(x) for x in l.split()] for l in lines[1:] if l.strip()]
    out_cols = [head.index(v.name) for v in outs]
    unzip = extract(fmu)
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzip,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="eval")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    bad = 0
    t, h = 0.0, 1.0
    for k, row in enumerate(rows):
        slave.setReal([v.valueReference for v in ins], [float(x) for x in row])
        slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        got = slave.getReal([v.valueReference for v in outs])
        exp = [want[k][c] for c in out_cols]
        if not all(close(g, e) for g, e in zip(got, exp)):
            bad += 1
            if bad <= 3:
                print(f"  {name} row {k} inputs {row}: FMU {got} != fcl eval {exp}")
    slave.terminate()
    slave.freeInstance()
    print(f"{'ok  ' if bad == 0 else 'FAIL'} {rules}: {len(rows)} rows, {len(outs)} outputs, {bad} mismatching rows")
    return bad == 0 and len(rows) > 0


def main(fcl_exe, out_dir, *files):
    results = [check(fcl_exe, out_dir, f) for f in files]
    passed = sum(results)
    print(f"{passed} passed, {len(results) - passed} failed")
    return 0 if all(results) and results else 1


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
