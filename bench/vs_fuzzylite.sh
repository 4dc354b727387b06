#!/usr/bin/env bash
# Times fuzzylite 6 (`fuzzylite benchmark`) and `fcl bench` on the same FCL files
# and the same input rows, in one run, and prints the ratio of evaluations per
# second (fcl / fuzzylite).
#
#   bench/vs_fuzzylite.sh [FILE.fcl ...]
#
# Without arguments: bench/robot5.fcl (5 inputs, 2 outputs, 14 rules),
# bench/mixed.fcl (trapezoids and a Gaussian on the output) and the Mamdani
# examples of the Debian package (/usr/share/doc/fuzzylite/examples/mamdani).
# fuzzylite runs at its default resolution 100 (FCL cannot set another one);
# fcl runs exactly and at --resolution 100.
# Environment: ROWS (random rows per file, default 1000), RUNS (fuzzylite passes
# over the rows, default 20), FCL_SECONDS (seconds per fcl measurement, default 1),
# SEED (default 42), REPEATS (each measurement is taken this many times, in
# turns, and its fastest kept; default 3).
set -euo pipefail
cd "$(dirname "$0")/.."

ROWS=${ROWS:-1000}
RUNS=${RUNS:-20}
FCL_SECONDS=${FCL_SECONDS:-1}
SEED=${SEED:-42}
REPEATS=${REPEATS:-3}
EXAMPLES=/usr/share/doc/fuzzylite/examples

if ! command -v fuzzylite >/dev/null 2>&1; then
  echo "vs_fuzzylite.sh: fuzzylite is not installed; run \`bash scripts/setup.sh\`" >&2
  exit 1
fi

if [ $# -gt 0 ]; then
  files=("$@")
else
  files=(bench/robot5.fcl bench/mixed.fcl)
  while IFS= read -r f; do files+=("$f"); done < <(find "$EXAMPLES/mamdani" -name '*.fcl' | sort)
fi

cargo build --quiet --release -p fcl --bin fcl
target_dir=$(cargo metadata --format-version 1 --no-deps |
  sed -n 's/.*"target_directory":"\([^"]*\)".*/\1/p')
FCL="$target_dir/release/fcl"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Prints ns per evaluation from `fuzzylite benchmark ENGINE.fll INPUTS.fld RUNS`:
# its row holds `evaluations` in field 8 and, after the `nanoseconds` field,
# sum(t) and mean(t), the mean time of one pass over the rows.
fuzzylite_ns() {
  fuzzylite benchmark "$1" "$2" "$RUNS" | awk -F'\t' 'NR == 2 {
      for (i = 1; i <= NF; i++) if ($i == "nanoseconds") { printf "%.1f\n", $(i + 2) / $8; exit }
    }'
}

# Prints ns per evaluation from `fcl bench`; its warnings go to a log shown on failure.
fcl_ns() {
  if ! "$FCL" bench "$@" --seconds "$FCL_SECONDS" 2>"$work/fcl.log" >"$work/fcl.out"; then
    cat "$work/fcl.log" >&2
    return 1
  fi
  sed -n 's/^ns per evaluation: //p' "$work/fcl.out"
}

# Fails unless $2 is a positive number.
need_number() {
  if ! awk -v x="$2" 'BEGIN { exit !(x + 0 > 0) }'; then
    echo "vs_fuzzylite.sh: no timing from $1 (got '$2')" >&2
    exit 1
  fi
}

# The smaller of two numbers (the second when the first is empty).
min_of() {
  awk -v a="$1" -v b="$2" 'BEGIN { print (a == "" || b + 0 < a + 0) ? b : a }'
}

ratios=()
printf '%-28s %6s %6s %12s %12s %12s %10s %10s\n' file inputs rules \
  'fuzzylite ns' 'fcl@100 ns' 'fcl exact ns' 'x (@100)' 'x (exact)'
for f in "${files[@]}"; do
  name=$(basename "$f" .fcl)
  fll="$work/$name.fll"
  fuzzylite -i "$f" -if fcl -o "$fll" -of fll -decimals 12 >/dev/null
  if [ ! -s "$fll" ]; then
    echo "vs_fuzzylite.sh: fuzzylite could not import $f" >&2
    exit 1
  fi
  # The same random rows for both engines, uniform within each input's RANGE.
  inputs="$work/$name.fld"
  awk -v rows="$ROWS" -v seed="$SEED" -f bench/random_rows.awk "$fll" > "$inputs"
  n_inputs=$(grep -c '^InputVariable:' "$fll")
  n_rules=$(grep -c '^  rule:' "$fll")
  # The three measurements take turns, REPEATS times, and each keeps its
  # fastest: on a shared machine the noise only ever adds time.
  fl="" r100="" exact=""
  for _ in $(seq "$REPEATS"); do
    a=$(fuzzylite_ns "$fll" "$inputs")
    b=$(fcl_ns "$f" --input "$inputs" --resolution 100)
    c=$(fcl_ns "$f" --input "$inputs")
    need_number "fuzzylite benchmark on $f" "$a"
    need_number "fcl bench --resolution 100 on $f" "$b"
    need_number "fcl bench on $f" "$c"
    fl=$(min_of "$fl" "$a")
    r100=$(min_of "$r100" "$b")
    exact=$(min_of "$exact" "$c")
  done
  ratios+=("$fl $r100 $exact")
  awk -v n="$name" -v ni="$n_inputs" -v nr="$n_rules" -v fl="$fl" -v a="$r100" -v b="$exact" \
    'BEGIN { printf "%-28s %6d %6d %12.1f %12.1f %12.1f %10.1f %10.1f\n", n, ni, nr, fl, a, b, fl / a, fl / b }'
done
printf '%s\n' "${ratios[@]}" | awk '
  { a += log($1 / $2); b += log($1 / $3); n++ }
  END { printf "%-28s %6s %6s %12s %12s %12s %10.1f %10.1f\n", "geometric mean", "", "", "", "", "", exp(a / n), exp(b / n) }'
echo "x = fuzzylite ns per evaluation / fcl ns per evaluation (higher is faster);"
echo "$ROWS random rows per file, fuzzylite: $RUNS passes, fcl: ${FCL_SECONDS}s per measurement;"
echo "each the fastest of $REPEATS measurements taken in turns."
