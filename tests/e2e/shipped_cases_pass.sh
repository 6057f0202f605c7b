# Every shipped case passes with its reference shaders, through the real renderer.
source "$(dirname "$0")/lib.sh"
expect_status 0 "$SHADERCHECK" run "$SOURCE_DIR/cases" --json "$TMP/r.json" --junit "$TMP/r.xml"
n=$(verdicts "$TMP/r.json" | grep -c " pass$")
total=$(verdicts "$TMP/r.json" | wc -l)
[ "$n" -eq "$total" ] && [ "$total" -ge 12 ] || fail "$n of $total shipped cases passed"
expect_output "$total passed, 0 failed"
echo "ok: $total shipped cases pass"
