#!/usr/bin/env bash
# Benchmark (a report): what a run of vbi spends before its work, against
# the baseline run it starts (vbi response, vehicle + 3 points, CSV to a
# file): the median of 41 runs each of vbi --version (loading the shared
# libraries, GSL, FFTW, OpenMP, the C++ runtime; no work) and of the run.
# Target: start-up under 20 % of the run.  Usage: bench/startup.sh BUILD_DIR
set -u
B=${1:-build}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
python3 - "$B/vbi" "$TMP/r.csv" <<'PY'
import subprocess, sys, time
vbi, out = sys.argv[1], sys.argv[2]
def median(cmd, n=41):
    ts = []
    for _ in range(n):
        t = time.perf_counter()
        subprocess.run(cmd, stdout=subprocess.DEVNULL, check=True)
        ts.append(time.perf_counter() - t)
    return sorted(ts)[n // 2]
start, run = median([vbi, "--version"]), median([vbi, "response", "--at", "0.25,0.45,0.5", "-o", out])
none = median(["true"])  # a process that does nothing: what any run pays to exist
libs = sum(1 for l in subprocess.run(["ldd", vbi], capture_output=True, text=True).stdout.splitlines() if "=>" in l)
print("startup benchmark: vbi --version %.2f ms (%d shared libraries), vbi response on the baseline %.2f ms" % (start * 1e3, libs, run * 1e3))
print("  start-up share of the run: %.0f %%  (target < 20 %%: %s)" % (100 * start / run, "met" if start / run < 0.2 else "NOT met"))
print("  (a process that does nothing, true, takes %.2f ms, %.0f %% of the run: vbi's start-up above it %.2f ms)"
      % (none * 1e3, 100 * none / run, (start - none) * 1e3))
PY
