#!/usr/bin/env bash
# The whole test suite, set-up included: what CI runs and what the README gives.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export WMR_PYTHON="$(pwd)/.venv/bin/python"
# Property tests run a fixed set of cases here, so that this suite (and CI)
# passes or fails the same way every time; plain `cargo test` draws fresh
# cases each run (set PROPTEST_RNG_SEED to a number to replay one).
export PROPTEST_RNG_SEED="${PROPTEST_RNG_SEED:-20261212}"
cargo fmt --all -- --check
cargo build --release --workspace --all-targets
cargo clippy --release --workspace --all-targets -- -D warnings
cargo test --release --workspace
cargo run --release
python3 scripts/check_out.py out
python3 scripts/readme_check.py
