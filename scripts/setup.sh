#!/usr/bin/env bash
# Installs what the tests need on a clean Debian machine with Rust, gcc and Python 3.11:
# the fuzzylite reference engine, valgrind, unzip, and a Python venv with fmpy and fmutool.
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
echo "setup: fuzzylite $(command -v fuzzylite), valgrind $(command -v valgrind), python $(pwd)/.venv/bin/python"
