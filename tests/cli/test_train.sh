# Axle sets and road profiles from the CLI: vbi response / coupled columns,
# contact forces, the road under each wheel, peaks on a set, and the refusals.
. "$(dirname "$0")/lib.sh"

cat > "$TMP/train.csv" <<'CSV'
offset_m,load_N,mv_kg,fv_hz,xi_v
0,60000,,,
3,50000,5000,2.2,0.08
6.5,70000,,,
9,40000,4000,3.1,0.1
CSV
cat > "$TMP/forces.csv" <<'CSV'
offset_m,load_N
0,100000
7,100000
CSV

# the paper baseline is untouched by the new options' defaults
run response; cp "$OUT" "$TMP/base.csv"
run response --damping mass; check "explicit defaults: byte-identical output" cmp -s "$OUT" "$TMP/base.csv"

# one sprung axle given as a file = the paper's vehicle (columns yv,vv,av),
# its load mv g = 22680 x 9.8 as the double the library forms
printf 'offset_m,load_N,mv_kg,fv_hz,xi_v\n0,222264.00000000003,22680,300,0.2\n' > "$TMP/one.csv"
run response --axles "$TMP/one.csv" --at 0.5
check "one-axle set: exit 0" [ "$RC" -eq 0 ]
check "one-axle set: columns" [ "$(header "$OUT")" = "t,x,yv,vv,av,fc1,r1,yb@0.5,vb@0.5,ab@0.5" ]
"$VBI" response --at 0.5 > "$TMP/paper.csv"
check "one-axle set = the paper's vehicle (yv, av, yb bit for bit)" awk -F, '
  /^#/ || $1 == "t" { next }
  FNR == NR { n++; y[n] = $3; a[n] = $5; b[n] = $6; next }
  { i++; d = $3 - y[i]; if (d < 0) d = -d; if (d > dy) dy = d; s = y[i] < 0 ? -y[i] : y[i]; if (s > my) my = s;
    d = $5 - a[i]; if (d < 0) d = -d; if (d > da) da = d; s = a[i] < 0 ? -a[i] : a[i]; if (s > ma) ma = s;
    d = $8 - b[i]; if (d < 0) d = -d; if (d > db) db = d; s = b[i] < 0 ? -b[i] : b[i]; if (s > mb) mb = s }
  END { exit !(i == n && i > 3000 && dy == 0 && da == 0 && db == 0 && my > 0) }' "$TMP/paper.csv" "$OUT"

# a train on an ISO road (an approach of 3 + 2000 x 8.94 mm puts the first
# wheel's samples on vbi profile's grid below)
run response --axles "$TMP/train.csv" --profile iso:C,seed=3 --approach 20.88 --after 1 --at 0.5
check "train: exit 0" [ "$RC" -eq 0 ]
check "train: per-vehicle columns" [ "$(header "$OUT")" = "t,x,yv1,vv1,av1,yv2,vv2,av2,fc1,fc2,r1,r2,yb@0.5,vb@0.5,ab@0.5" ]
cp "$OUT" "$TMP/train_out.csv"
texit=$(meta "$OUT" t_exit_s)
check "train: record to the last exit + 1 s" awk -v n="$(rows "$OUT")" -v te="$texit" 'BEGIN { exit !(n == int((te + 1) / 1e-3) + 1 || n == int((te + 1) / 1e-3)) }'
check "train: fc = P + m a_v for both vehicles" awk -F, '/^#/ || $1 == "t" { next }
  { d1 = $9 - (50000 + 5000 * $5); d2 = $10 - (40000 + 4000 * $8); if (d1 < 0) d1 = -d1; if (d2 < 0) d2 = -d2;
    n++; if (d1 > 1e-9 * 50000 || d2 > 1e-9 * 40000) bad++ } END { exit bad > 0 || n < 1000 }' "$OUT"
# the road under vehicle 1 (axle 2, 3 m behind) is vbi profile at x = v t - 3
"$VBI" profile --profile iso:C,seed=3 --approach 20.88 --dx 0.00894 > "$TMP/road.csv"
check "train: r1 is the profile under the wheel" awk -F, '
  FNR == NR { if ($0 !~ /^#/ && $1 != "x_m") r[sprintf("%.6f", $1)] = $2; next }
  /^#/ || $1 == "t" { next }
  { x = sprintf("%.6f", 8.94 * $1 - 3); if (x in r) { n++; d = $11 - r[x]; if (d < 0) d = -d; if (d > 1e-12) bad++ } }
  END { exit !(n > 1000 && bad == 0) }' "$TMP/road.csv" "$OUT"
check "train: metadata names both vehicles" bash -c "grep -q '^# vehicle_2: axle 4' '$OUT'"

# moving forces alone: bridge columns only
run response --axles "$TMP/forces.csv" --at 0.25,0.5
check "forces: columns" [ "$(header "$OUT")" = "t,x,yb@0.25,vb@0.25,ab@0.25,yb@0.5,vb@0.5,ab@0.5" ]

# coupled with the same set
run coupled --axles "$TMP/train.csv" --profile iso:C,seed=3 --approach 20 --after 1 --at 0.5 --modes 4
check "coupled train: exit 0" [ "$RC" -eq 0 ]
check "coupled train: same columns" [ "$(header "$OUT")" = "$(header "$TMP/train_out.csv")" ]
# with light bodies (50 and 40 kg on the same loads) the coupled deck is the decoupled one to 1 %
sed -e 's/^3,50000,5000,/3,50000,50,/' -e 's/^9,40000,4000,/9,40000,40,/' "$TMP/train.csv" > "$TMP/light.csv"
"$VBI" coupled --axles "$TMP/light.csv" --profile iso:C,seed=3 --approach 20 --after 1 --at 0.5 --modes 4 > "$TMP/coupled_light.csv"
"$VBI" response --axles "$TMP/light.csv" --profile iso:C,seed=3 --approach 20 --after 1 --at 0.5 --modes 4 > "$TMP/exact_light.csv"
_c() { awk -F, 'FNR == NR { if (!/^#/ && $1 != "t") { n++; y[n] = $13 }; next } /^#/ || $1 == "t" { next }
  { i++; d = $13 - y[i]; if (d < 0) d = -d; if (d > D) D = d; s = y[i] < 0 ? -y[i] : y[i]; if (s > S) S = s }
  END { exit !(n > 1000 && i == n && S > 0 && D < 0.01 * S) }' "$TMP/exact_light.csv" "$TMP/coupled_light.csv"; }
check "coupled train, light bodies: the deck within 1 % of the exact decoupled answer" _c

# peaks and converge on a set
run peaks --axles "$TMP/train.csv" --profile iso:C,seed=3 --approach 20 --signal yv1,av2,ab@0.5
check "peaks on a set: rows named yv1, av2" bash -c "grep -q '^yv1,' '$OUT' && grep -q '^av2,' '$OUT'"
run converge --axles "$TMP/train.csv" --reference-modes 50
check "converge on a set: 6 outputs" [ "$(rows "$OUT")" -eq 6 ]

# damping laws reach the engine: a constant 5 % damps the free vibration faster than mass damping
run response --axles "$TMP/forces.csv" --at 0.5 --after 2 --damping constant --xi-b 0.05
rc_c=$RC
tail -n 200 "$OUT" | awk -F, '{ v = $3 < 0 ? -$3 : $3; if (v > m) m = v } END { print m + 0 }' > "$TMP/c.txt"
run response --axles "$TMP/forces.csv" --at 0.5 --after 2
rc_m=$RC
tail -n 200 "$OUT" | awk -F, '{ v = $3 < 0 ? -$3 : $3; if (v > m) m = v } END { print m + 0 }' > "$TMP/m.txt"
_c() { [ "$rc_c" -eq 0 ] && [ "$rc_m" -eq 0 ] && awk -v c="$(cat "$TMP/c.txt")" -v m="$(cat "$TMP/m.txt")" 'BEGIN { exit !(c > 0 && m > 0 && c < 0.5 * m) }'; }
check "constant 5 % damping: smaller free vibration at the end than mass 1 %" _c

# refusals: one line, exit 2, nothing written
printf 'offset_m,load_N\n0,1e5\n5,1e5\n3,1e5\n' > "$TMP/unsorted.csv"
usage_error "unsorted.csv:4" response --axles "$TMP/unsorted.csv"
printf 'offset_m,load_N\n0,1e5\n0,1e5\n' > "$TMP/dup.csv"
usage_error "dup.csv:3" response --axles "$TMP/dup.csv"
printf 'offset_m,load_N\n0,-1e5\n' > "$TMP/neg.csv"
usage_error "neg.csv:2" response --axles "$TMP/neg.csv"
printf 'offset_m,load_N\n0,abc\n' > "$TMP/cell.csv"
usage_error "cell.csv:2" response --axles "$TMP/cell.csv"
usage_error "--profile" response --profile iso:K
usage_error "--profile" response --profile iso:C,nmin=2,nmax=1
usage_error "--profile" response --profile iso:C,harmonics=0
usage_error "--profile" response --profile iso:C,harmonics=30000
usage_error "--signal" identify --axles "$TMP/train.csv" --signal vehicle9
run sweep --profile iso:A --param v --values 8,9
_c() { [ "$RC" -eq 0 ] && [ "$(rows "$OUT")" -eq 2 ] && grep -q "^# profile" "$OUT"; }
check "vbi sweep takes a road (and axle sets): its rows, the road in the metadata" _c
usage_error "--axles" terms --axles "$TMP/forces.csv"
run response --axles "$TMP/unsorted.csv" -o "$TMP/never.csv"
check "refused: no output file" [ ! -e "$TMP/never.csv" ]

run profile --profile iso:A --psd /nonexistent/psd.csv -o "$TMP/road_never.csv"
check "an unwritable --psd file is named as --psd, nothing written" bash -c "[ $RC -ne 0 ] && grep -q -- '--psd /nonexistent/psd.csv' '$ERR' && [ ! -e '$TMP/road_never.csv' ]"

summary cli-train
