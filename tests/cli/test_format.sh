# The C sources keep .clang-format's style (clang-format --dry-run
# -Werror over every tracked C file), and commit subjects stay within 72
# characters from this check's introduction on (git's rule).
. "$(dirname "$0")/lib.sh"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
cd "$ROOT" || exit 1
if ! git rev-parse --git-dir >/dev/null 2>&1; then
  echo "cli-format: not a git work tree: nothing to check"
elif ! command -v clang-format >/dev/null; then
  bad "clang-format is not installed (scripts/deps installs it)"
else
  files=$(git ls-files 'src/*.c' 'src/*.h' 'src/*.cc' 'src/*.inc' 'include/*.h' 'tests/*.c' 'tests/*.h' 'bench/*.c' \
    'bench/*.h' 'examples/*.c')
  if clang-format --dry-run -Werror $files >"$TMP/fmt.out" 2>&1; then ok
  else bad "clang-format: $(grep -c 'error:' "$TMP/fmt.out") lines off the style, first: $(grep -m1 'error:' "$TMP/fmt.out")"; fi
  # the subjects since the style was set (older ones predate the rule)
  long=$(git log --format=%s 3af5dad..HEAD 2>/dev/null | awk 'length > 72' | head -3)
  check "commit subjects within 72 characters${long:+: $long}" [ -z "$long" ]
fi
summary cli-format
