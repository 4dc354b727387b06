#!/usr/bin/env bash
# The whole test suite, set-up included: what CI runs and what the README gives.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export WMR_PYTHON="$(pwd)/.venv/bin/python"
cargo fmt --all -- --check
cargo build --release --workspace --all-targets
cargo clippy --release --workspace --all-targets -- -D warnings
cargo test --release --workspace
cargo run --release
python3 scripts/check_out.py out
python3 scripts/readme_check.py
