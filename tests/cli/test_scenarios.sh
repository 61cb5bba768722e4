# vbi sweep --scenarios FILE: a CSV of parameter sets, rows that begin with
# its columns, each equal to the same scenario run by --param/--values, and
# the refusals (with the file's line).
. "$(dirname "$0")/lib.sh"

# tail_cols FILE NCOL: the results, after the scenario's first NCOL columns and
# before scenario,seed,status (the index and seed differ when run alone)
tail_cols() { grep -v '^#' "$1" | tail -n +2 | cut -d, -f"$(($2 + 1))"- | rev | cut -d, -f4- | rev; }

printf 'v\n8\n9.5\n' >"$TMP/one.csv"
run sweep --scenarios "$TMP/one.csv"
cp "$OUT" "$TMP/a.csv"
run sweep --param v --values 8,9.5
cp "$OUT" "$TMP/b.csv"
_c() { [ "$(grep -v '^#' "$TMP/a.csv")" = "$(grep -v '^#' "$TMP/b.csv")" ]; }
check "one column v: the same rows as --param v --values 8,9.5" _c

printf 'v,mv,xi_b\n8,20000,0.02\n9,25000,0.01\n' >"$TMP/two.csv"
run sweep --scenarios "$TMP/two.csv" --bc ss
_c() { [ "$RC" -eq 0 ] && [ "$(header "$OUT" | cut -d, -f1-4)" = "v,mv,xi_b,max_av_m_s2" ] && [ "$(rows "$OUT")" -eq 2 ]; }
check "three columns: v,mv,xi_b first, in the file's order, then the results" _c
cp "$OUT" "$TMP/c.csv"
run sweep --param v --values 9 --mv 25000 --xi-b 0.01 --bc ss
_c() { [ "$(tail_cols "$TMP/c.csv" 3 | tail -n 1)" = "$(tail_cols "$OUT" 1)" ]; }
check "row 2 equals the same scenario run alone" _c
_c() { [ "$(tail_cols "$OUT" 1 | tr -cd , | wc -c)" -gt 10 ]; }
check "(the compared results are the row's result cells)" _c
check "the metadata name the file" grep -q "^# vbi .* sweep of 2 scenarios from $TMP/two.csv" "$TMP/c.csv"

printf 'v,colour\n8,1\n' >"$TMP/bad1.csv"
usage_error "bad1.csv:1: column 'colour' is not a parameter" sweep --scenarios "$TMP/bad1.csv"
printf 'v,mv\n8,20000\n9,heavy\n' >"$TMP/bad2.csv"
usage_error "bad2.csv:3: 'heavy' is not a number" sweep --scenarios "$TMP/bad2.csv"
printf 'v,modes\n8,2.5\n' >"$TMP/bad3.csv"
usage_error "bad3.csv:2: modes" sweep --scenarios "$TMP/bad3.csv"
printf 'v\n-3\n' >"$TMP/bad4.csv"
usage_error "bad4.csv:2:" sweep --scenarios "$TMP/bad4.csv"
printf 'v,v\n8,9\n' >"$TMP/bad5.csv"
usage_error "twice" sweep --scenarios "$TMP/bad5.csv"
usage_error "--mv" sweep --scenarios "$TMP/two.csv" --mv 3000
usage_error "--param" sweep --scenarios "$TMP/one.csv" --param v
usage_error "--scenarios" sweep --scenarios "$TMP/none.csv"
usage_error "--scenarios" plot sweep --scenarios "$TMP/one.csv" -o "$TMP/x.png"

summary cli-scenarios
