# bless writes only missing or changed goldens and lists them; run never writes
# goldens; render writes PNG or EXR, and the same EXR render gives the same bytes.
source "$(dirname "$0")/lib.sh"
mkdir -p "$TMP/c" "$TMP/g"
for f in specular-highlight specular-oblique; do
  sed -e 's|\.\./\.\./shaders|'"$SOURCE_DIR"'/shaders|g' -e 's|\.\./\.\./golden|'"$TMP"'/g|' \
      "$SOURCE_DIR/cases/specular/$f.yaml" >"$TMP/c/$f.yaml"
done
expect_status 2 "$SHADERCHECK" run "$TMP/c"
[ -z "$(ls "$TMP/g")" ] || fail "run wrote a golden"
expect_output "create it with \`shadercheck bless\`"
expect_status 0 "$SHADERCHECK" bless "$TMP/c"
expect_output "wrote $TMP/g/specular-highlight.png"
expect_output "wrote $TMP/g/specular-oblique.png"
expect_status 0 "$SHADERCHECK" bless "$TMP/c"
grep -q "wrote" "$TMP/out" && fail "bless rewrote unchanged goldens"
expect_status 0 "$SHADERCHECK" run "$TMP/c"
# A changed shader: bless rewrites that golden only.
sed -i 's|specular.frag|../tests/e2e/shaders/reflect_sign.frag|' "$TMP/c/specular-oblique.yaml"
expect_status 0 "$SHADERCHECK" bless "$TMP/c"
expect_output "wrote $TMP/g/specular-oblique.png"
grep -q "wrote $TMP/g/specular-highlight.png" "$TMP/out" && fail "bless rewrote a golden that still passes"
# A shader that yields NaN is never blessed.
sed -i 's|reflect_sign.frag|pow_no_max.frag|' "$TMP/c/specular-oblique.yaml"
expect_status 1 "$SHADERCHECK" bless "$TMP/c"
expect_output "not blessed"
# render: PNG and EXR; EXR bytes are reproducible.
expect_status 0 "$SHADERCHECK" render "$TMP/c/specular-highlight.yaml" -o "$TMP/a.exr"
expect_status 0 "$SHADERCHECK" render "$TMP/c/specular-highlight.yaml" -o "$TMP/b.exr"
cmp "$TMP/a.exr" "$TMP/b.exr" || fail "EXR output is not byte-reproducible"
expect_status 0 "$SHADERCHECK" render "$TMP/c/specular-highlight.yaml" -o "$TMP/a.png"
cmp "$TMP/a.png" "$TMP/g/specular-highlight.png" || fail "render -o PNG differs from the blessed golden"
expect_status 2 "$SHADERCHECK" render "$TMP/c/specular-highlight.yaml" -o "$TMP/a.jpg"
# EXR goldens work end to end too.
sed -e 's|specular-highlight.png|specular-highlight.exr|' "$TMP/c/specular-highlight.yaml" >"$TMP/c/exr.yaml"
expect_status 0 "$SHADERCHECK" bless "$TMP/c/exr.yaml"
expect_status 0 "$SHADERCHECK" run "$TMP/c/exr.yaml"
echo "ok: bless/render behave"
# Alternate goldens: one keyed to this renderer is used (and is what bless writes);
# one keyed to another renderer is ignored.
sed -e 's|specular-highlight.png|alt-main.png|' "$TMP/c/specular-highlight.yaml" >"$TMP/c/alt.yaml"
cp "$TMP/g/specular-oblique.png" "$TMP/g/alt-main.png"      # a golden that does not match
cp "$TMP/g/specular-highlight.png" "$TMP/g/alt-llvmpipe.png" # the right image, keyed to llvmpipe
printf 'alternates:\n  - {file: %s, renderer: llvmpipe}\n  - {file: %s, renderer: no-such-gpu}\n' \
  "$TMP/g/alt-llvmpipe.png" "$TMP/g/specular-oblique.png" >>"$TMP/c/alt.yaml"
expect_status 0 "$SHADERCHECK" run "$TMP/c/alt.yaml" --json "$TMP/alt.json"
grep -q "alt-llvmpipe.png" "$TMP/alt.json" || fail "the keyed alternate was not the golden that matched"
sed -i 's|renderer: llvmpipe|renderer: no-such-cpu|' "$TMP/c/alt.yaml"
expect_status 1 "$SHADERCHECK" run "$TMP/c/alt.yaml"
sed -i 's|renderer: no-such-cpu|renderer: llvmpipe|' "$TMP/c/alt.yaml"
rm "$TMP/g/alt-llvmpipe.png"
expect_status 2 "$SHADERCHECK" run "$TMP/c/alt.yaml"
expect_output "alt-llvmpipe.png"
expect_status 0 "$SHADERCHECK" bless "$TMP/c/alt.yaml"
expect_output "wrote $TMP/g/alt-llvmpipe.png"
cmp "$TMP/g/alt-main.png" "$TMP/g/specular-oblique.png" || fail "bless wrote the main golden instead of the keyed one"
echo "ok: alternates"
# Digests: bless writes the sidecar beside the goldens; a golden replaced by other
# pixels is never vouched for by a stale entry (the key is the file's content).
[ -f "$TMP/g/.shadercheck-digests" ] || fail "bless wrote no digest sidecar"
grep -q "specular-highlight.png" "$TMP/g/.shadercheck-digests" || fail "sidecar lacks a golden"
SHADERCHECK_CACHE_DIR=off expect_status 0 "$SHADERCHECK" run "$TMP/c/specular-highlight.yaml"
cp "$TMP/g/specular-oblique.png" "$TMP/g/specular-highlight.png"
SHADERCHECK_CACHE_DIR=off expect_status 1 "$SHADERCHECK" run "$TMP/c/specular-highlight.yaml"
expect_status 1 "$SHADERCHECK" run "$TMP/c/specular-highlight.yaml"
echo "ok: digest sidecar"
