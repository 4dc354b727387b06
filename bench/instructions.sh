#!/usr/bin/env bash
# Counts the instructions of one `Engine::evaluate` call with callgrind, which
# counts instructions rather than seconds: the numbers repeat run after run,
# whatever else the machine is doing. Use it to compare two builds of the
# engine (before/after a change) where timing on a noisy machine cannot.
#
#   bench/instructions.sh [FILE.fcl ...]
#
# Without arguments: the files of bench/vs_fuzzylite.sh. Environment: FCL (the
# fcl binary, default: built in release), OTHER (a second fcl binary: adds a
# column of its counts and the ratio OTHER / FCL), FUZZYLITE=1 (adds the
# instructions of one evaluation by `fuzzylite benchmark` at its default
# resolution 100, on 200 random rows within the input ranges, and the ratio
# fuzzylite / FCL), PASSES (passes over the 1000 random rows, default 3),
# RESOLUTION (pass --resolution N).
set -euo pipefail
cd "$(dirname "$0")/.."
PASSES=${PASSES:-3}
EXAMPLES=/usr/share/doc/fuzzylite/examples

if ! command -v valgrind >/dev/null 2>&1; then
  echo "instructions.sh: valgrind is not installed; run \`bash scripts/setup.sh\`" >&2
  exit 1
fi
if [ -z "${FCL:-}" ]; then
  cargo build --quiet --release -p fcl --bin fcl
  target_dir=$(cargo metadata --format-version 1 --no-deps |
    sed -n 's/.*"target_directory":"\([^"]*\)".*/\1/p')
  FCL="$target_dir/release/fcl"
fi
if [ $# -gt 0 ]; then
  files=("$@")
else
  files=(bench/robot5.fcl bench/mixed.fcl)
  while IFS= read -r f; do files+=("$f"); done < <(find "$EXAMPLES/mamdani" -name '*.fcl' | sort)
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Prints instructions per evaluation of binary $1 on file $2.
per_eval() {
  local extra=()
  if [ -n "${RESOLUTION:-}" ]; then extra=(--resolution "$RESOLUTION"); fi
  valgrind --tool=callgrind --callgrind-out-file="$work/cg.out" \
    --toggle-collect='fuzzy_dsl::engine::Engine::evaluate' \
    "$1" bench "$2" --passes "$PASSES" --rows 1000 "${extra[@]}" >"$work/bench.out" 2>"$work/vg.log" || {
    cat "$work/vg.log" >&2
    return 1
  }
  local evals ir
  evals=$(sed -n 's/^evaluations: \([0-9]*\) .*/\1/p' "$work/bench.out")
  ir=$(sed -n 's/^summary: //p' "$work/cg.out")
  awk -v ir="$ir" -v n="$evals" 'BEGIN { printf "%.0f\n", ir / n }'
}

# Prints fuzzylite's instructions per evaluation on file $1: the difference
# between 3 passes and 1 pass of `fuzzylite benchmark` over 200 random rows,
# so start-up and import cancel out.
fuzzylite_per_eval() {
  local fll="$work/fl.fll" fld="$work/fl.fld" rows=200 c1 c3
  fuzzylite -i "$1" -if fcl -o "$fll" -of fll -decimals 12 >/dev/null
  awk -v rows="$rows" -v seed=42 -f bench/random_rows.awk "$fll" >"$fld"
  c1=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null fuzzylite benchmark "$fll" "$fld" 1 2>&1 >/dev/null |
    sed -n 's/.*Collected : //p')
  c3=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null fuzzylite benchmark "$fll" "$fld" 3 2>&1 >/dev/null |
    sed -n 's/.*Collected : //p')
  awk -v a="$c1" -v b="$c3" -v n="$rows" 'BEGIN { printf "%.0f\n", (b - a) / (2 * n) }'
}

header=(file 'fcl instr')
[ -n "${OTHER:-}" ] && header+=('other instr' 'other/fcl')
[ -n "${FUZZYLITE:-}" ] && header+=('fuzzylite instr' 'fuzzylite/fcl')
printf '%-28s' "${header[0]}"
printf ' %15s' "${header[@]:1}"
printf '\n'
for f in "${files[@]}"; do
  name=$(basename "$f" .fcl)
  a=$(per_eval "$FCL" "$f")
  printf '%-28s %15s' "$name" "$a"
  if [ -n "${OTHER:-}" ]; then
    b=$(per_eval "$OTHER" "$f")
    printf ' %15s %15.2f' "$b" "$(awk -v a="$a" -v b="$b" 'BEGIN { print b / a }')"
  fi
  if [ -n "${FUZZYLITE:-}" ]; then
    c=$(fuzzylite_per_eval "$f")
    printf ' %15s %15.2f' "$c" "$(awk -v a="$a" -v c="$c" 'BEGIN { print c / a }')"
  fi
  printf '\n'
done
echo "instructions per Engine::evaluate call (callgrind), $PASSES passes over 1000 random rows"
