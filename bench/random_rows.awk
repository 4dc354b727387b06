# Reads an FLL file (fuzzylite's export) and prints an .fld input table: a
# header of the input names, then `rows` rows drawn uniformly within each
# input's range, seeded by `seed`. Used by vs_fuzzylite.sh and instructions.sh:
#   awk -v rows=1000 -v seed=42 -f bench/random_rows.awk ENGINE.fll > INPUTS.fld
/^InputVariable:/ { n++; name[n] = $2; in_input = 1; next }
/^[A-Za-z]/ { in_input = 0 }
in_input && $1 == "range:" { lo[n] = $2; hi[n] = $3 }
END {
  srand(seed)
  for (i = 1; i <= n; i++) printf "%s%s", name[i], (i < n ? " " : "\n")
  for (r = 0; r < rows; r++)
    for (i = 1; i <= n; i++)
      printf "%.17g%s", lo[i] + (hi[i] - lo[i]) * rand(), (i < n ? " " : "\n")
}
