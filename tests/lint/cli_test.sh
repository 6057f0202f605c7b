#!/bin/sh
# Exit statuses and formats of `shadercheck lint`: 0 clean, 1 findings at or above
# --fail-on, 2 usage errors. Usage: cli_test.sh SHADERCHECK TEST_SHADERS_DIR
set -u
sc=$1
dir=$2
fails=0
expect() {  # expect STATUS ARGS...
  want=$1; shift
  "$sc" lint --no-config "$@" >/tmp/sc_lint_cli.$$ 2>&1
  got=$?
  if [ "$got" != "$want" ]; then
    echo "FAIL: shadercheck lint $* exited $got, expected $want"; cat /tmp/sc_lint_cli.$$; fails=$((fails + 1))
  else
    echo "ok: ($got) shadercheck lint $*"
  fi
}
expect 0 "$dir/float-equality/silent.frag"
expect 0 "$dir/float-equality/fires.frag"                      # warnings only, --fail-on error
expect 1 --fail-on warning "$dir/float-equality/fires.frag"
expect 0 --fail-on warning "$dir/reflect-light-direction/fires.frag"   # a note
expect 1 --fail-on note "$dir/reflect-light-direction/fires.frag"
expect 1 "$dir/misc/broken"
expect 1 --vertex "$dir/interface-input-not-written/fires.vert" --fragment "$dir/interface-input-not-written/fires.frag"
expect 2 "$dir/misc/stage/shader.glsl"                          # no stage
expect 0 --stage fragment "$dir/misc/stage/shader.glsl"
expect 2 "$dir/does-not-exist.frag"
expect 2 --format yaml "$dir/float-equality/silent.frag"
expect 2 --fail-on loud "$dir/float-equality/silent.frag"
expect 2 --vertex "$dir/float-equality/silent.frag"
expect 2 --bogus-flag
expect 2
expect 0 --list-rules
expect 0 --list-rules --format markdown
for f in json sarif github junit; do
  expect 1 --format "$f" --fail-on warning "$dir/float-equality/fires.frag"
done
expect 1 -I "$dir/misc/include/lib" --fail-on warning "$dir/misc/include/main.frag"
expect 1 --cases "$dir/case-value-type/fires.yaml"
expect 0 --cases "$dir/case-value-type/silent.yaml"

# The text format: gcc-style line, the source line and a caret, then the summary.
out=$("$sc" lint --no-config "$dir/float-equality/fires.frag")
echo "$out" | grep -q "fires.frag:7:18: warning: floating-point comparison with '==': .* \[float-equality\]" \
  || { echo "FAIL: text format"; echo "$out"; fails=$((fails + 1)); }
echo "$out" | grep -q "^                   \^$" || { echo "FAIL: caret line"; echo "$out"; fails=$((fails + 1)); }
echo "$out" | grep -q "shadercheck lint: 0 errors, 2 warnings, 0 notes in 1 file" || { echo "FAIL: summary"; fails=$((fails + 1)); }
# --list-rules lists every rule with its severity.
"$sc" lint --list-rules | grep -q "^pow-unclamped-base  *warning  *pow() whose base" || { echo "FAIL: --list-rules"; fails=$((fails + 1)); }
# -o writes the report to a file.
"$sc" lint --no-config --format sarif -o /tmp/sc_lint_cli.$$.sarif "$dir/float-equality/fires.frag" >/dev/null
grep -q '"version": "2.1.0"' /tmp/sc_lint_cli.$$.sarif || { echo "FAIL: -o sarif"; fails=$((fails + 1)); }
rm -f /tmp/sc_lint_cli.$$ /tmp/sc_lint_cli.$$.sarif
[ "$fails" = 0 ] && echo "all passed"
exit "$fails"
