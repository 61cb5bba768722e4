# The Python package (python/vbi) under pytest, on the library of this
# build: its summary in the runner's form.  Debian's python3 with its
# python3-numpy and python3-pytest (scripts/deps installs them).
. "$(dirname "$0")/lib.sh"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
PY=${VBI_PYTHON:-/usr/bin/python3}
abs() { case $1 in /*) printf '%s' "$1" ;; *) printf '%s' "$ROOT/$1" ;; esac; }
export PYTHONPATH=$ROOT/python VBI_LIBRARY=$(abs "${BUILD:-build}")/libvbi.so VBI=$(abs "$VBI")
if [ -n "${SAN:-}" ]; then
  # an instrumented library in an uninstrumented interpreter: the runtimes first
  export LD_PRELOAD="$(cc -print-file-name=libasan.so) $(cc -print-file-name=libubsan.so)"
  export ASAN_OPTIONS=detect_leaks=0:verify_asan_link_order=0
fi
"$PY" -m pytest -q -p no:cacheprovider "$ROOT/python/tests" >"$TMP/py.out" 2>&1
rc=$?
# the interface: the python3 first on PATH imports the package after make
if (cd "$TMP" && PYTHONPATH=$ROOT/python python3 -c 'import vbi; vbi.modes(n=1)') >"$TMP/imp.out" 2>&1; then
  p_extra=1; f_extra=0
else
  p_extra=0; f_extra=1; echo "FAIL: PYTHONPATH=python python3 -c 'import vbi': $(tail -n 1 "$TMP/imp.out")"
fi
p=$(grep -oE '[0-9]+ passed' "$TMP/py.out" | tail -1 | cut -d' ' -f1)
f=$(grep -oE '[0-9]+ (failed|error)' "$TMP/py.out" | awk '{ s += $1 } END { print s + 0 }')
[ "$rc" -ne 0 ] && grep -E "^(FAILED|ERROR)|Error" "$TMP/py.out" | head -20
[ "$rc" -ne 0 ] && [ "${f:-0}" -eq 0 ] && f=1
echo "python: $((${p:-0} + p_extra)) passed, $((${f:-0} + f_extra)) failed"
[ "$rc" -eq 0 ] && [ "$f_extra" -eq 0 ]
