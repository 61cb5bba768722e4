#!/usr/bin/env bash
# Benchmark (a report): vbi sweep over 100 000 baseline scenarios (the
# paper's baseline, its damping drawn within +-1 %, so every record has the
# baseline's length): throughput with 1 and 2 threads, with 1 and 2 MPI
# ranks (one thread each), CSV against HDF5; and the peak memory (the
# largest resident set of the processes) at 10 000 and 100 000 scenarios,
# target: the same.  Usage: bench/scale.sh BUILD_DIR [SCENARIOS]
set -u
B=${1:-build}
N=${2:-100000}
VBI=$B/vbi
VBI_MPI=$B/vbi-mpi
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
plan() { printf 'xi_b ~ uniform(0.0099, 0.0101)\ndraws = %s\n' "$1" >"$TMP/p$1.plan"; echo "$TMP/p$1.plan"; }
MPIRUN=(mpirun --oversubscribe)
[ "$(id -u)" -eq 0 ] && MPIRUN+=(--allow-run-as-root)

# run LABEL CMD...: seconds and the peak resident set (MiB) of CMD and its children
run() {
  local label=$1; shift
  python3 - "$@" <<'EOF' >"$TMP/r"
import resource, subprocess, sys, time
t = time.monotonic()
rc = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL).returncode
dt = time.monotonic() - t
print(rc, dt, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024)
EOF
  read -r rc secs mib <"$TMP/r"
  if [ "$rc" -ne 0 ]; then echo "scale benchmark: '$label' failed (exit $rc)" >&2; exit 1; fi
  eval "T_$label=$secs M_$label=$mib"
}

P=$(plan "$N")
P10=$(plan 10000)
run t1 env OMP_NUM_THREADS=1 "$VBI" sweep --scenarios "$P" -o "$TMP/a.csv"
run t2 env OMP_NUM_THREADS=2 "$VBI" sweep --scenarios "$P" -o "$TMP/b.csv"
run h5 env OMP_NUM_THREADS=2 "$VBI" sweep --scenarios "$P" -o "$TMP/b.h5"
run r1 "${MPIRUN[@]}" -x OMP_NUM_THREADS=1 -np 1 "$VBI_MPI" sweep --scenarios "$P" -o "$TMP/c.csv"
run r2 "${MPIRUN[@]}" -x OMP_NUM_THREADS=1 -np 2 "$VBI_MPI" sweep --scenarios "$P" -o "$TMP/d.csv"
run m10 env OMP_NUM_THREADS=2 "$VBI" sweep --scenarios "$P10" -o "$TMP/e.csv"
same=yes
cmp -s "$TMP/a.csv" "$TMP/b.csv" && cmp -s "$TMP/a.csv" "$TMP/c.csv" && cmp -s "$TMP/a.csv" "$TMP/d.csv" || same=NO
rate() { awk -v n="$N" -v t="$1" 'BEGIN { printf "%7.0f/s", n / t }'; }
echo "scale benchmark: vbi sweep of $N baseline scenarios (refined reading, 5 modes read)"
printf '  1 thread,  CSV:                %s  (%.1f s)\n' "$(rate "$T_t1")" "$T_t1"
printf '  2 threads, CSV:                %s  (%.1f s)\n' "$(rate "$T_t2")" "$T_t2"
printf '  2 threads, HDF5:               %s  (%.1f s)\n' "$(rate "$T_h5")" "$T_h5"
printf '  MPI 1 rank x 1 thread, CSV:    %s  (%.1f s)\n' "$(rate "$T_r1")" "$T_r1"
printf '  MPI 2 ranks x 1 thread, CSV:   %s  (%.1f s)\n' "$(rate "$T_r2")" "$T_r2"
printf '  rows identical across threads and ranks: %s\n' "$same"
printf '  peak memory, 2 threads: %.1f MiB at 10 000 scenarios, %.1f MiB at %s (target: the same: %s)\n' \
  "$M_m10" "$M_t2" "$N" "$(awk -v a="$M_m10" -v b="$M_t2" 'BEGIN { print (b <= 1.1 * a + 2) ? "met" : "NOT met" }')"
