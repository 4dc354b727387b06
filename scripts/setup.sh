#!/usr/bin/env bash
# Installs what the tests need on a clean Debian machine with Rust, gcc and Python 3.11:
# the fuzzylite reference engine, valgrind, unzip, and a Python venv with fmpy and fmutool,
# plus cargo-zigbuild and zig (PyPI `cargo-zigbuild`, which brings `ziglang`) so that the
# FMU library is built against glibc 2.17 (fmu-embed/build.rs; scripts/test.sh puts
# .venv/bin on PATH). Without them the build still works, for this machine's glibc only.
set -euo pipefail
cd "$(dirname "$0")/.."

need_apt=()
command -v fuzzylite >/dev/null 2>&1 || need_apt+=(fuzzylite)
command -v valgrind >/dev/null 2>&1 || need_apt+=(valgrind)
command -v unzip >/dev/null 2>&1 || need_apt+=(unzip)
if [ ${#need_apt[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${need_apt[@]}"
fi

if [ ! -x .venv/bin/python ] || ! .venv/bin/python -c "import fmpy, fmu_manipulation_toolbox" 2>/dev/null; then
  # A dangling link or a half-made venv would make `venv` fail with "File exists".
  rm -rf .venv
  python3 -m venv .venv
  .venv/bin/pip install -q --disable-pip-version-check fmpy==0.3.32 fmu-manipulation-toolbox==2.0
fi
# Prebuilt wheels (no compile, unlike `cargo install cargo-zigbuild`). cargo-zigbuild finds
# zig with `python3 -m ziglang`, so the venv's python3 must come first on PATH.
if [ ! -x .venv/bin/cargo-zigbuild ] || ! .venv/bin/python -m ziglang version >/dev/null 2>&1; then
  .venv/bin/pip install -q --disable-pip-version-check cargo-zigbuild==0.24.1 ziglang==0.17.1 ||
    echo "setup: warning: cargo-zigbuild/ziglang not installed; the FMUs will need this machine's glibc"
fi
zig_note="zig $(.venv/bin/python -m ziglang version 2>/dev/null || echo missing)"
echo "setup: $zig_note, cargo-zigbuild $(.venv/bin/cargo-zigbuild --version 2>/dev/null || echo missing)"
echo "setup: fuzzylite $(command -v fuzzylite), valgrind $(command -v valgrind), python $(pwd)/.venv/bin/python"
