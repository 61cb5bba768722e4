# vbi coupled, vbi decoupling, vbi compare.
. "$(dirname "$0")/lib.sh"

"$VBI" response --at 0.45 -o "$TMP/exact.csv"
run coupled --at 0.45
check "coupled exit 0" [ "$RC" -eq 0 ]
check "coupled: the columns of vbi response" [ "$(header "$OUT")" = "$(header "$TMP/exact.csv")" ]
check "coupled: same samples" [ "$(rows "$OUT")" -eq "$(rows "$TMP/exact.csv")" ]
check "coupled: solver in the metadata" grep -q '^# vbi .* coupled: coupled model, GSL odeiv2 rk8pd' "$OUT"
check "coupled: one solver line, not the closed form's too" [ "$(grep -c '^# vbi ' "$OUT")" -eq 1 ]
cp "$OUT" "$TMP/coupled.csv"
run coupled --after 0.2 --modes 4 --dt 0.002
_c() { [ "$RC" -eq 0 ] && [ "$(rows "$OUT")" -eq 1805 ]; }; check "coupled --after" _c
usage_error "--tol" coupled --tol 0
usage_error "--tol" coupled --tol 2
usage_error "--v" coupled --v -1

run decoupling --modes 6
check "decoupling exit 0" [ "$RC" -eq 0 ]
check "decoupling header" [ "$(header "$OUT")" = "d_yv,d_av,d_yb,d_ab,df_bridge_pct,df_vehicle_pct,lost_bridge,lost_vehicle,max_av_decoupled_m_s2,max_av_coupled_m_s2,decoupling_av_over_g" ]
check "decoupling: displacements within 1e-3" awk -F, '!/^#/ && $1 != "d_yv" { exit !($1 < 1e-3 && $3 < 1e-3 && $1 > 0) }' "$OUT"
usage_error "--peaks" decoupling --peaks 0

# the exact solution against itself
run compare --input "$TMP/exact.csv" --signal av --tol 1e-12
check "compare with itself: exit 0 within 1e-12" [ "$RC" -eq 0 ]
check "compare header" [ "$(header "$OUT")" = "metric,value,unit" ]
check "compare with itself: max relative error <= 1e-12" awk -F, '$1 == "max_rel_error" { exit !($2 <= 1e-12) }' "$OUT"
check "compare with itself: same frequencies" awk -F, '$1 ~ /^f_diff_/ { d = $2 < 0 ? -$2 : $2; if (d > 1e-9) bad = 1 } END { exit bad }' "$OUT"
for m in max_abs_error rel_l2_error peak_exact peak_input peak_diff peak_time_exact peak_time_input peak_time_diff f_diff_5 within_tol; do
  check "compare reports $m" grep -q "^$m," "$OUT"
done
run compare --input "$TMP/exact.csv" --signal ab@0.45 --column ab@0.45 --time-column t
_c() { [ "$RC" -eq 0 ] && awk -F, '$1 == "max_rel_error" { exit !($2 <= 1e-12) }' "$OUT"; }; check "compare a bridge column by name" _c

# against the coupled solution: a real difference, so a tight --tol fails
run compare --input "$TMP/coupled.csv" --signal yv --tol 1e-6
_c() { [ "$RC" -eq 1 ] && grep -q "exceeds --tol" "$ERR"; }; check "compare with the coupled solution: exit 1 beyond --tol" _c
check "... and the report is still printed" awk -F, '$1 == "max_rel_error" { exit !($2 > 1e-6 && $2 < 1e-3) }' "$OUT"

# a perturbed copy with a known error: +1e-5 m/s^2 on one sample
awk -F, 'BEGIN { OFS = "," } !/^#/ && $1 == "1.5" { $5 = sprintf("%.17g", $5 + 1e-5) } { print }' "$TMP/exact.csv" >"$TMP/pert.csv"
run compare --input "$TMP/pert.csv" --signal av
check "perturbed copy: max abs error = 1e-5" awk -F, '$1 == "max_abs_error" { exit !($2 > 0.99999e-5 && $2 < 1.00001e-5) }' "$OUT"

# whitespace separated, no header, non-uniform times (an adaptive solver)
grep -v '^#' "$TMP/exact.csv" | tail -n +2 | awk -F, 'NR % 3 != 0 { print $1, $3 }' >"$TMP/ws.txt"
run compare --input "$TMP/ws.txt" --time-column 1 --column 2 --signal yv
_c() { [ "$RC" -eq 0 ] && grep -q '^# sampling: non-uniform' "$OUT"; }; check "whitespace, no header, non-uniform time" _c
check "non-uniform: still exact" awk -F, '$1 == "max_rel_error" { exit !($2 <= 1e-12) }' "$OUT"

usage_error "No such file" compare --input "$TMP/nope.csv" --signal av
usage_error "no column 'zz'" compare --input "$TMP/exact.csv" --signal av --column zz
sed '30s/,[^,]*$/,oops/' "$TMP/exact.csv" >"$TMP/badcell.csv"
usage_error "badcell.csv:30:" compare --input "$TMP/badcell.csv" --signal ab@0.45
awk -F, 'BEGIN { OFS = "," } !/^#/ && $1 == "0.1" { $1 = 0.05 } { print }' "$TMP/exact.csv" >"$TMP/back.csv"
usage_error "time does not increase" compare --input "$TMP/back.csv" --signal av
printf 't,av\n' >"$TMP/late.csv"; for i in $(seq 0 19); do echo "$((i * 20))e-2,0"; done >>"$TMP/late.csv"
usage_error "outside the modelled record" compare --input "$TMP/late.csv" --signal av
run compare --input "$TMP/late.csv" --signal av --after 1
check "--after extends the record" [ "$RC" -eq 0 ]
usage_error "--signal" compare --input "$TMP/exact.csv" --signal xv
usage_error "--signal" compare --input "$TMP/exact.csv"
usage_error "--input" compare --signal av
usage_error "--tol" compare --input "$TMP/exact.csv" --signal av --tol -1

summary cli-compare
