# Shared by the shell tests: pass/fail bookkeeping and exact image comparison.
# shellcheck shell=bash
# Needs IDIFF set to OpenImageIO's idiff.
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }
# Images equal pixel for pixel (idiff -fail 0: no difference at all).
same_image() { "$IDIFF" -q -fail 0 -failpercent 0 "$1" "$2" >/dev/null 2>&1; }
# The verdict: prints the count and exits non-zero when anything failed.
finish() {
  echo "$failures failure(s)"
  [ "$failures" -eq 0 ]
}
