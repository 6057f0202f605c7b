# Broken submissions checked against the reference goldens each get the right
# verdict, with compiler messages on the submission's own file and line.
source "$(dirname "$0")/lib.sh"
C="$SOURCE_DIR/cases"
S="$E2E/shaders"
check() {  # check CASE FRAGMENT WANTED-VERDICT WANTED-STATUS
  expect_status "$4" "$SHADERCHECK" run "$C/$1" --fragment "$S/$2" --json "$TMP/r.json"
  local got
  got=$(verdict_of "$TMP/r.json" "$(basename "$1" .yaml)")
  [ "$got" = "$3" ] || fail "$2 on $1: expected $3, got $got"
  echo "ok: $2 on $1 -> $got"
}
check basic_lighting/basic-lit-away.yaml compile_error.frag compile_error 1
expect_output "compile_error.frag:20:27: error: \`lightColour' undeclared"
check basic_lighting/basic-lit-away.yaml link_error.frag link_error 1
expect_output "declared as type \`vec3', but fragment shader input declared as type \`vec4'"
check basic_lighting/basic-lit-away.yaml missing_max_diffuse.frag fail 1
check specular/specular-highlight.yaml reflect_sign.frag fail 1
check specular/specular-oblique.yaml reflect_sign.frag fail 1
check specular/specular-oblique.yaml pow_no_max.frag nonfinite 1
expect_output "NaN or Inf"
# run prints the pair's lint findings, on the submission's own line.
expect_output "pow_no_max.frag:26:18: warning: pow() base may be negative"
expect_output "[pow-unclamped-base]"
expect_status 1 "$SHADERCHECK" run "$C/specular/specular-oblique.yaml" --fragment "$S/pow_no_max.frag" --no-lint
grep -q "pow-unclamped-base" "$TMP/out" && fail "--no-lint still linted"
check materials/materials-gold.yaml hardcoded_shininess.frag fail 1
check materials/materials-emerald-away.yaml hardcoded_shininess.frag fail 1
# The reference shader itself, given explicitly, still passes.
check specular/specular-highlight.yaml ../../../shaders/specular.frag pass 0

# #include: run expands it as lint does (one resolver), and a missing one is the same
# located message in both.
mkdir -p "$TMP/inc"
{ head -n 1 "$SOURCE_DIR/shaders/specular.frag"; echo '#include "part.glsl"'; tail -n +2 "$SOURCE_DIR/shaders/specular.frag"; } \
  >"$TMP/inc/s.frag"
echo 'const float kUnused = 1.0;' >"$TMP/inc/part.glsl"
expect_status 0 "$SHADERCHECK" run "$SOURCE_DIR/cases/specular/specular-highlight.yaml" --fragment "$TMP/inc/s.frag"
expect_status 0 "$SHADERCHECK" lint --no-config "$TMP/inc/s.frag"
rm "$TMP/inc/part.glsl"
expect_status 1 "$SHADERCHECK" run "$SOURCE_DIR/cases/specular/specular-highlight.yaml" --fragment "$TMP/inc/s.frag"
expect_output "s.frag:2:10: error: cannot find include file 'part.glsl'"
expect_status 1 "$SHADERCHECK" lint --no-config "$TMP/inc/s.frag"
expect_output "s.frag:2:10: error: cannot find include file 'part.glsl'"
echo "ok: #include the same in run and lint"
