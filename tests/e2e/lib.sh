# Helpers for the end-to-end tests (sourced). $SHADERCHECK is the binary under
# test and $SOURCE_DIR the repository, both set by ctest.
set -euo pipefail
: "${SHADERCHECK:?set by ctest}" "${SOURCE_DIR:?set by ctest}"
E2E="$SOURCE_DIR/tests/e2e"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

# expect_status WANT CMD...: runs CMD, keeps its output in $TMP/out, checks the exit status.
expect_status() {
  local want=$1; shift
  local got=0
  "$@" >"$TMP/out" 2>&1 || got=$?
  if [ "$got" -ne "$want" ]; then
    cat "$TMP/out" >&2
    fail "expected exit status $want, got $got: $*"
  fi
}

# verdicts FILE.json: prints "name verdict" per case, sorted.
verdicts() {
  python3 -c 'import json,sys
for c in json.load(open(sys.argv[1]))["cases"]: print(c["name"], c["verdict"])' "$1" | sort
}

# verdict_of FILE.json NAME
verdict_of() {
  python3 -c 'import json,sys
print(next(c["verdict"] for c in json.load(open(sys.argv[1]))["cases"] if c["name"] == sys.argv[2]))' "$1" "$2"
}

expect_output() { grep -qF -- "$1" "$TMP/out" || { cat "$TMP/out" >&2; fail "output lacks: $1"; }; }
