#!/usr/bin/env python3
"""Runs every ```sh and ```python block of README.md, in order, from the repo root.

A ```console block is shown, not run (the two top-level commands: running the test
suite from inside the test suite would recurse). Python blocks run with the venv's
interpreter ($WMR_PYTHON, else .venv/bin/python). Exits 1 on the first failure.
"""
import os
import re
import subprocess
import sys

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
readme = open(os.path.join(root, "README.md"), encoding="utf-8").read()
python = os.environ.get("WMR_PYTHON") or os.path.join(root, ".venv", "bin", "python")
blocks = re.findall(r"^```(sh|python)\n(.*?)^```", readme, flags=re.S | re.M)
if not blocks:
    sys.exit("readme_check: no runnable blocks found in README.md")
env = dict(os.environ, PATH=os.path.join(root, ".venv", "bin") + os.pathsep + os.environ["PATH"])
for n, (lang, body) in enumerate(blocks, 1):
    print(f"--- README block {n} ({lang}) ---\n{body}", flush=True)
    cmd = ["bash", "-euo", "pipefail", "-c", body] if lang == "sh" else [python, "-c", body]
    rc = subprocess.run(cmd, cwd=root, env=env).returncode
    if rc != 0:
        sys.exit(f"readme_check: block {n} ({lang}) failed with exit code {rc}")
print(f"readme_check: {len(blocks)} passed, 0 failed")
