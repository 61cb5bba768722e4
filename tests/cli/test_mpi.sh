# vbi sweep across MPI ranks (build/vbi-mpi, make MPI=1's binary): the
# rows of mpirun -np 2 and -np 3 identical to one process's, CSV and HDF5,
# row for row; refusals from rank 0 alone; other commands refused.
. "$(dirname "$0")/lib.sh"

if [ -z "${VBI_MPI:-}" ]; then
  # the sanitizer build leaves MPI out (Open MPI's allocations read as leaks)
  if [ -n "${SAN:-}" ]; then echo "cli-mpi: 0 passed, 0 failed"; exit 0; fi
  echo "FAIL: VBI_MPI is not set (make check builds build/vbi-mpi)"; echo "cli-mpi: 0 passed, 1 failed"; exit 1
fi
MPIRUN=(mpirun --oversubscribe -x OMP_NUM_THREADS=1)
[ "$(id -u)" -eq 0 ] && MPIRUN+=(--allow-run-as-root)
h5col() { h5dump -A 0 -m %.17g -d "$2" -y -O "$TMP/h5col.ddl" "$1" | tr ',' '\n' | tr -d ' ' | sed '/^$/d'; }

cat >"$TMP/mc.plan" <<'EOF'
v = 5:30:1
xi_b ~ normal(0.02, 0.005) in [0.005, 0.05]
fv ~ uniform(100, 400)
draws = 12
seed = 11
EOF
OMP_NUM_THREADS=2 "$VBI" sweep --scenarios "$TMP/mc.plan" -o "$TMP/serial.csv"
OMP_NUM_THREADS=2 "$VBI" sweep --scenarios "$TMP/mc.plan" -o "$TMP/serial.h5"
check "the serial runs" [ -s "$TMP/serial.csv" ]
for np in 2 3; do
  "${MPIRUN[@]}" -np $np "$VBI_MPI" sweep --scenarios "$TMP/mc.plan" -o "$TMP/mpi$np.csv" >"$TMP/out" 2>"$TMP/err"
  rc=$?
  _c() { [ "$rc" -eq 0 ] && cmp -s "$TMP/serial.csv" "$TMP/mpi$np.csv" && [ "$(grep -vc '^#' "$TMP/mpi$np.csv")" -eq 313 ] &&
    [ ! -s "$TMP/out" ]; }
  check "mpirun -np $np: the CSV identical to one process's, row for row (312 scenarios)" _c
done
# ranks of other thread counts (other node sizes): rank 0's chunks all the same
M2=(mpirun --oversubscribe)
[ "$(id -u)" -eq 0 ] && M2+=(--allow-run-as-root)
"${M2[@]}" -np 1 -x OMP_NUM_THREADS=2 "$VBI_MPI" sweep --scenarios "$TMP/mc.plan" -o "$TMP/het.csv" : \
  -np 2 -x OMP_NUM_THREADS=1 "$VBI_MPI" sweep --scenarios "$TMP/mc.plan" -o "$TMP/het.csv" >/dev/null 2>&1
check "ranks with 2, 1 and 1 threads: the same CSV" cmp -s "$TMP/serial.csv" "$TMP/het.csv"
"${M2[@]}" -np 1 -x OMP_NUM_THREADS=1 "$VBI_MPI" sweep --scenarios "$TMP/mc.plan" -o "$TMP/het2.csv" : \
  -np 1 -x OMP_NUM_THREADS=2 "$VBI_MPI" sweep --scenarios "$TMP/mc.plan" -o "$TMP/het2.csv" >/dev/null 2>&1
check "ranks with 1 and 2 threads: the same CSV" cmp -s "$TMP/serial.csv" "$TMP/het2.csv"
"${MPIRUN[@]}" -np 2 "$VBI_MPI" sweep --scenarios "$TMP/mc.plan" -o "$TMP/mpi.h5" >/dev/null 2>&1
_c() { for d in v xi_b max_av_m_s2 f_id_1_hz err_5_pct scenario seed status; do
    [ "$(h5col "$TMP/mpi.h5" /sweep/$d)" = "$(h5col "$TMP/serial.h5" /sweep/$d)" ] || return 1; done
  [ "$(h5col "$TMP/mpi.h5" /sweep/scenario | grep -c .)" -eq 312 ]; }
check "mpirun -np 2: the HDF5 datasets identical to one process's" _c
"${MPIRUN[@]}" -np 2 "$VBI_MPI" sweep --scenarios "$TMP/mc.plan" --subset 100:140 >"$TMP/sub.csv" 2>/dev/null
_c() { [ "$(grep -v '^#' "$TMP/sub.csv" | tail -n +2)" = "$(grep -v '^#' "$TMP/serial.csv" | sed -n 101,141p)" ]; }
check "mpirun -np 2 --subset 100:140 to standard output: the same rows" _c
# one process of the MPI build: the serial run
OMP_NUM_THREADS=2 "$VBI_MPI" sweep --scenarios "$TMP/mc.plan" -o "$TMP/one.csv"
check "the MPI build without mpirun: the serial rows" cmp -s "$TMP/one.csv" "$TMP/serial.csv"

printf 'v = 8\nspeed = 3\n' >"$TMP/bad.plan"
"${MPIRUN[@]}" -np 2 "$VBI_MPI" sweep --scenarios "$TMP/bad.plan" -o "$TMP/bad.csv" >"$TMP/out" 2>"$TMP/err"
rc=$?
_c() { [ "$rc" -ne 0 ] && [ "$(grep -c "bad.plan:2: 'speed' is not a parameter" "$TMP/err")" -eq 1 ] && [ ! -e "$TMP/bad.csv" ] &&
  [ ! -e "$TMP/bad.csv.part" ]; }
check "a refusal under mpirun: one line, from rank 0 alone, nothing written" _c
"${MPIRUN[@]}" -np 2 "$VBI_MPI" sweep --scenarios "$TMP/mc.plan" -o "$TMP/no/dir/x.csv" >"$TMP/out" 2>"$TMP/err"
rc=$?
_c() { [ "$rc" -ne 0 ] && [ "$(grep -c "cannot write" "$TMP/err")" -eq 1 ]; }
check "an output that cannot be written: refused before work, every rank stops" _c
"${MPIRUN[@]}" -np 2 "$VBI_MPI" modes >"$TMP/out" 2>"$TMP/err"
rc=$?
_c() { [ "$rc" -ne 0 ] && [ ! -s "$TMP/out" ] && grep -q "only vbi sweep" "$TMP/err"; }
check "other commands under mpirun: refused" _c

summary cli-mpi
