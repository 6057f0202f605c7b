# verify-golden: every shipped golden agrees with the CPU reference, and a golden
# drawn by a wrong shader (or a case with no reference model) is told apart.
source "$SOURCE_DIR/tests/e2e/lib.sh"
expect_status 0 "$SHADERCHECK" verify-golden "$SOURCE_DIR/cases"
expect_output ' 0 disagree'
grep -c '^PASS: ' "$TMP/out" | grep -qx "$(ls "$SOURCE_DIR"/cases/*/*.yaml | wc -l)" || { cat "$TMP/out"; fail "not every case checked"; }

# A golden blessed from a wrong shader must fail: reflect(lightDir, n) without the minus.
sed 's/reflect(-lightDir, norm)/reflect(lightDir, norm)/' "$SOURCE_DIR/shaders/specular.frag" >"$TMP/bad.frag"
sed "s|\.\./\.\./shaders/|$SOURCE_DIR/shaders/|g; s|golden: .*|golden: $TMP/bad.png|" \
  "$SOURCE_DIR/cases/specular/specular-highlight.yaml" >"$TMP/specular-highlight.yaml"
expect_status 0 "$SHADERCHECK" render "$TMP/specular-highlight.yaml" --fragment "$TMP/bad.frag" -o "$TMP/bad.png"
expect_status 1 "$SHADERCHECK" verify-golden "$TMP/specular-highlight.yaml" --out "$TMP/o"
expect_output 'FAIL: specular-highlight'
[ -s "$TMP/o/specular-highlight.ref.png" ] || fail "no reference image written"

# A golden drawn from a camera moved by 0.03 (silhouettes move by a pixel or two) fails too.
sed "s|\.\./\.\./shaders/|$SOURCE_DIR/shaders/|g; s|golden: .*|golden: $TMP/moved.png|" \
  "$SOURCE_DIR/cases/basic_lighting/basic-lit-faces.yaml" >"$TMP/basic-lit-faces.yaml"
sed 's|position: \[2, 1.5, 3\]|position: [2.03, 1.5, 3]|' "$TMP/basic-lit-faces.yaml" >"$TMP/moved.yaml"
grep -q 2.03 "$TMP/moved.yaml" || fail "camera not moved"
expect_status 0 "$SHADERCHECK" render "$TMP/moved.yaml" -o "$TMP/moved.png"
expect_status 1 "$SHADERCHECK" verify-golden "$TMP/basic-lit-faces.yaml"
expect_output 'FAIL: basic-lit-faces'

# A case whose shaders have no reference model is UNSUPPORTED, not a failure.
cp "$SOURCE_DIR/shaders/specular.frag" "$TMP/student.frag"
sed "s|\.\./\.\./shaders/specular.frag|$TMP/student.frag|; s|\.\./\.\./|$SOURCE_DIR/|g" \
  "$SOURCE_DIR/cases/specular/specular-highlight.yaml" >"$TMP/student.yaml"
expect_status 0 "$SHADERCHECK" verify-golden "$TMP/student.yaml"
expect_output "UNSUPPORTED: student: 'main': no reference model for fragment shader 'student.frag'"
echo "ok: verify-golden"
