# `lint --mesa` opens its context through the render layer's loader: the same
# findings through OSMesa and EGL (SHADERCHECK_RENDERER picks the backend for
# `auto`), Mesa's own warning among them. Skipped (77) unless both backends work.
source "$(dirname "$0")/lib.sh"
: "${RENDER_PROBE:?set by ctest}"
"$RENDER_PROBE" >"$TMP/probe" || true
for b in osmesa egl; do
  grep -q "^backend $b ok" "$TMP/probe" || { cat "$TMP/probe"; echo "SKIP: backend $b does not work here"; exit 77; }
done
for b in osmesa egl; do
  SHADERCHECK_RENDERER=$b expect_status 1 "$SHADERCHECK" lint --mesa --no-config "$E2E/shaders" --format json
  cp "$TMP/out" "$TMP/$b.json"
  grep -q '"mesa-compile"' "$TMP/$b.json" || { cat "$TMP/$b.json" >&2; fail "$b: no finding from Mesa's compiler"; }
done
cmp "$TMP/osmesa.json" "$TMP/egl.json" || { diff "$TMP/osmesa.json" "$TMP/egl.json" >&2; fail "lint --mesa differs by backend"; }
# A byte-order mark before a comment and #version: Mesa's "#version must appear on the first
# line" is the mark's doing, so the one finding is glslang's message naming the mark.
for f in bom_comment_before_version bom_before_version; do
  expect_status 1 "$SHADERCHECK" lint --mesa --no-config "$SOURCE_DIR/tests/lint/shaders/missing-version/$f.frag"
  [ "$(grep -c ': error: ' "$TMP/out")" = 1 ] && grep -q "1:1: error: a UTF-8 byte-order mark .*\[compile\]" "$TMP/out" ||
    { cat "$TMP/out" >&2; fail "$f: the byte-order mark is not one finding under --mesa"; }
done
SHADERCHECK_RENDERER=nonsense expect_status 2 "$SHADERCHECK" lint --mesa --no-config "$E2E/shaders"
expect_output "SHADERCHECK_RENDERER"
echo "ok: lint --mesa gives the same findings through OSMesa and EGL"
