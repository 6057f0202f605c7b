# --cross-check softpipe re-renders on softpipe and reports verdicts that differ:
# Mesa 22's llvmpipe (Debian 12) silently stops a correct 100000-iteration loop at
# 65535 iterations. Mesa 25's (Debian 13) runs it to the end: there both drivers
# must agree on it instead.
source "$(dirname "$0")/lib.sh"
ST="$SOURCE_DIR/tests/accuracy/stability"
sed -e 's|\.\./\.\./\.\./shaders|'"$SOURCE_DIR"'/shaders|' -e 's|fragment: loop100k.frag|fragment: '"$ST"'/loop100k.frag|' \
    "$ST/loop-cap.yaml" >"$TMP/loop-cap.yaml"
GALLIUM_DRIVER=softpipe expect_status 0 "$SHADERCHECK" render "$TMP/loop-cap.yaml" -o "$TMP/loop-cap.png"
capped=1
"$SHADERCHECK" run "$TMP/loop-cap.yaml" >/dev/null 2>&1 || capped=0
capped=$((1 - capped))
if [ "$capped" = 1 ]; then  # llvmpipe: the loop cap bites
  expect_status 1 "$SHADERCHECK" run "$TMP/loop-cap.yaml" --cross-check softpipe --json "$TMP/r.json"
  expect_output "CROSS-CHECK: loop-cap: cross-check: fail here but pass on softpipe"
  expect_output "1 of 1 verdicts differ"
  grep -q '"rule": "cross-check"' "$TMP/r.json" || fail "the cross-check finding is not in the JSON report"
else
  echo "note: this llvmpipe does not stop the loop at 65535 (Mesa 25 or later): checking agreement"
  expect_status 0 "$SHADERCHECK" run "$TMP/loop-cap.yaml" --cross-check softpipe --json "$TMP/r.json"
  expect_output "0 of 1 verdicts differ"
fi
# Shipped cases agree on both drivers.
expect_status 0 "$SHADERCHECK" run "$SOURCE_DIR/cases/specular/specular-highlight.yaml" --cross-check softpipe
expect_output "0 of 1 verdicts differ"
echo "ok: cross-check"
