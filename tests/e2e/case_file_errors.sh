# Case-file mistakes give file:line:col messages and exit status 2; the valid
# cases of the same run are still run and reported.
source "$(dirname "$0")/lib.sh"
mkdir -p "$TMP/c"
V="$SOURCE_DIR/shaders/basic_lighting.vert"
F="$SOURCE_DIR/shaders/basic_lighting.frag"
cat >"$TMP/c/typo.yaml" <<YAML
shaders: {vertex: $V, fragment: $F}
camra: {position: [2, 1.5, 3]}
golden: $SOURCE_DIR/golden/basic-lit-faces.png
YAML
cat >"$TMP/c/syntax.yaml" <<YAML
shaders: {vertex: $V, fragment: $F
golden: x.png
YAML
cat >"$TMP/c/arity.yaml" <<YAML
shaders: {vertex: $V, fragment: $F}
uniforms:
  lightPos: [1.2, 1.0]
golden: $SOURCE_DIR/golden/basic-lit-faces.png
YAML
cat >"$TMP/c/missing.yaml" <<YAML
shaders: {vertex: $V, fragment: nowhere.frag}
golden: $SOURCE_DIR/golden/basic-lit-faces.png
YAML
cat >"$TMP/c/type.yaml" <<YAML
shaders: {vertex: $V, fragment: $F}
camera: {position: [2, 1.5, 3]}
uniforms:
  objectColor: [1.0, 0.5, 0.31]
  lightColor: [1.0, 1.0, 1.0]
  lightPos: [1.2, 1.0, 2.0]
  lightColr: [1, 1, 1]
golden: $SOURCE_DIR/golden/basic-lit-faces.png
YAML
cp "$SOURCE_DIR/cases/basic_lighting/basic-lit-faces.yaml" "$TMP/c/valid.yaml"
sed -i -e 's|\.\./\.\./shaders|'"$SOURCE_DIR"'/shaders|g' -e 's|\.\./\.\./golden|'"$SOURCE_DIR"'/golden|' "$TMP/c/valid.yaml"
expect_status 2 "$SHADERCHECK" run "$TMP/c" --json "$TMP/r.json"
expect_output "typo.yaml:2:1: error: camra: unknown key 'camra' (did you mean 'camera'?) [case-unknown-key]"
expect_output "syntax.yaml:"
expect_output "arity.yaml:3:13: error: uniforms.lightPos: the program declares vec3, which needs a list of 3 numbers, but the case gives a list of 2 numbers [uniform-type]"
grep -q "'lightPos' (vec3) is used by" "$TMP/out" && fail "a wrongly typed value is not also unbound"
expect_output "missing.yaml:1:"
expect_output "file not found"
expect_output "type.yaml:7:14: warning: uniforms.lightColr: 'lightColr' is not an active uniform"
expect_output "did you mean 'lightColor'?"
[ "$(verdict_of "$TMP/r.json" valid)" = pass ] || fail "the valid case was not run"
[ "$(verdict_of "$TMP/r.json" type)" = pass ] || fail "an unused binding is only a warning"
[ "$(verdict_of "$TMP/r.json" typo)" = error ] || fail "typo.yaml should be an error"
# Usage errors.
expect_status 2 "$SHADERCHECK" run "$TMP/does-not-exist"
expect_output "no such file or folder"
expect_status 2 "$SHADERCHECK" run "$TMP/c/valid.yaml" --jobs 0
expect_status 2 "$SHADERCHECK" run "$TMP/c/valid.yaml" --fragment "$TMP/nope.frag"
expect_status 2 "$SHADERCHECK" run
echo "ok: case-file errors located, exit 2, valid cases still run"
