# Shell test harness for the CLI: each check counts, failures say why, and
# the suite ends with "<suite>: N passed, N failed" (summed by tests/run).
VBI=${VBI:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/build/vbi}
PASS=0 FAIL=0
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

ok()   { PASS=$((PASS + 1)); }
bad()  { FAIL=$((FAIL + 1)); echo "FAIL: $*"; }
check() { local what=$1; shift; if "$@"; then ok; else bad "$what"; fi; }
# check runs one command: "check WHAT [ a ] && [ b ]" would leave [ b ] out of
# the count, so several conditions go in a function: _c() { [ a ] && [ b ]; }; check WHAT _c

# run ARGS...: sets RC, OUT (stdout file), ERR (stderr file)
run() { OUT=$TMP/out; ERR=$TMP/err; "$VBI" "$@" >"$OUT" 2>"$ERR"; RC=$?; }

# usage_error NEEDLE ARGS...: exit 2, nothing on stdout, one stderr line naming NEEDLE
usage_error() {
  local needle=$1; shift
  run "$@"
  if [ "$RC" -eq 2 ] && [ ! -s "$OUT" ] && [ "$(wc -l <"$ERR")" -eq 1 ] && grep -q -- "$needle" "$ERR"; then ok
  else bad "vbi $* -> rc $RC, stdout $(wc -c <"$OUT") bytes, stderr: $(head -c 300 "$ERR")"; fi
}

# header FILE: the first non-# line
header() { grep -v '^#' "$1" | head -n 1; }
rows() { grep -v '^#' "$1" | tail -n +2 | wc -l; }
# value NAME FILE: the value of a quantity,value or name,value,... row
value() { awk -F, -v q="$1" '!/^#/ && $1 == q { print $2 }' "$2"; }
meta() { sed -n "s/^# $2: //p" "$1" | head -n 1; }

summary() { echo "$1: $PASS passed, $FAIL failed"; [ "$FAIL" -eq 0 ]; }
