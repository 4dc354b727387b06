#!/usr/bin/env bash
# The whole test suite, set-up included: what CI runs and what the README gives.
#
# Steps, each with its own timing line ("step NAME: N s"):
#   setup    apt packages and the Python venv (scripts/setup.sh)
#   fmt      cargo fmt --check
#   clippy   cargo clippy on every target, warnings denied
#   build    one release build of every target (tests, benches, examples)
#   test     cargo test, without the two slow suites below
#   python   the FMUs in fmpy and fmutool (tests in `mod python`)
#   valgrind every FMU under valgrind memcheck (tests in `mod valgrind`)
#   run      `cargo run --release` (the main job) and the README's commands
# At the end: one line with the tests passed, failed and skipped over all steps,
# and how many were skipped because the external jFuzzyLogic corpus is absent
# (set FCL_CORPUS_DIR, or put it at ../shared/fcl-corpus/jfuzzylogic).
set -euo pipefail
cd "$(dirname "$0")/.."

log_dir=target/test-logs
mkdir -p "$log_dir"
rm -f "$log_dir"/*.log
start_all=$SECONDS

# step NAME CMD...: runs CMD, keeps its output in target/test-logs/NAME.log, and
# prints how long it took.
step() {
  local name=$1
  shift
  local t0=$SECONDS
  echo "=== step $name: $*"
  if ! "$@" 2>&1 | tee "$log_dir/$name.log"; then
    echo "step $name: FAILED after $((SECONDS - t0)) s"
    exit 1
  fi
  echo "step $name: $((SECONDS - t0)) s"
}

step setup bash scripts/setup.sh
export WMR_PYTHON="$(pwd)/.venv/bin/python"
# Property tests run a fixed set of cases here, so that this suite (and CI)
# passes or fails the same way every time; plain `cargo test` draws fresh
# cases each run (set PROPTEST_RNG_SEED to a number to replay one).
export PROPTEST_RNG_SEED="${PROPTEST_RNG_SEED:-20261212}"
# The zig toolchain from the venv, when present, makes the FMU library portable
# (glibc 2.17); see fmu-embed/build.rs.
export PATH="$(pwd)/.venv/bin:$HOME/.cargo/bin:$PATH"

step fmt cargo fmt --all -- --check
step clippy cargo clippy --release --workspace --all-targets -- -D warnings
step build cargo build --release --workspace --all-targets
step test cargo test --release --workspace --no-fail-fast -- --skip python:: --skip valgrind::
step python cargo test --release --workspace --no-fail-fast --test fmu_python --test export_fmu -- python::
step valgrind cargo test --release -p integration-tests --test valgrind -- valgrind::
step run bash -c 'cargo run --release && python3 scripts/check_out.py out && python3 scripts/readme_check.py'

# Totals over every `cargo test` step.
sum() { grep -ho "[0-9]* $1" "$log_dir"/{test,python,valgrind}.log | awk '{s += $1} END {print s + 0}'; }
passed=$(sum passed)
failed=$(sum failed)
skipped=$(sum ignored)
corpus=$(grep -hc "ignored, external jFuzzyLogic corpus" "$log_dir/test.log" || true)
echo "test.sh: done in $((SECONDS - start_all)) s"
if [ "${corpus:-0}" -gt 0 ]; then
  echo "test.sh: $corpus tests skipped: the external jFuzzyLogic corpus was not found (set FCL_CORPUS_DIR to run them)"
fi
echo "tests: $passed passed, $failed failed, $skipped skipped"
