"""fmpy validate and fmutool -check on each FMU given; exit 1 on any problem.

Usage: python check_fmus.py X.fmu [Y.fmu ...]
"""
import os
import subprocess
import sys

from fmpy.validation import validate_fmu


def main(paths):
    fmutool = os.path.join(os.path.dirname(sys.executable), "fmutool")
    failed = 0
    for path in paths:
        problems = validate_fmu(path)
        if problems:
            failed += 1
            print(f"FAIL fmpy validate {path}:")
            for p in problems:
                print("   ", p)
        else:
            print(f"ok   fmpy validate {path}: No problems found.")
        r = subprocess.run([fmutool, "-input", path, "-check"], capture_output=True, text=True)
        out = r.stdout + r.stderr
        bad = [l for l in out.splitlines() if "ERROR" in l.upper() and "No semantic error" not in l]
        if r.returncode != 0 or bad or "No semantic error" not in out or "compliant with FMI-2.0" not in out:
            failed += 1
            print(f"FAIL fmutool -check {path} (exit {r.returncode}):\n{out}")
        else:
            print(f"ok   fmutool -check {path}: compliant, no semantic error")
    print(f"{len(paths) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
