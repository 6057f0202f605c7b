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
echo "$out" | grep -q "fires.frag:20:20: note: floating-point comparison with '==' of a computed value: .* \[float-equality\]" \
  || { echo "FAIL: text format"; echo "$out"; fails=$((fails + 1)); }
echo "$out" | grep -q "^                     \^$" || { echo "FAIL: caret line"; echo "$out"; fails=$((fails + 1)); }
echo "$out" | grep -q "shadercheck lint: 0 errors, 1 warning, 18 notes in 1 file" || { echo "FAIL: summary"; fails=$((fails + 1)); }

# Names, folders, programs, targets and versions (issue 19), on shaders made here.
t=$(mktemp -d)
printf '#version 330 core\nlayout (location = 0) in vec3 p;\nout vec3 color;\nvoid main() { color = p; gl_Position = vec4(p, 1.0); }\n' > "$t/a_vs.glsl"
printf '#version 330 core\nin vec3 colour;\nout vec4 o;\nvoid main() { o = vec4(colour, 1.0); }\n' > "$t/a_fs.glsl"
expect 1 "$t"                                                    # name_vs.glsl + name_fs.glsl: a pair, with a typo
"$sc" lint --no-config "$t" | grep -q "did you mean 'color'" || { echo "FAIL: _vs/_fs pair"; fails=$((fails + 1)); }
mkdir "$t/unstaged" "$t/empty"
cp "$t/a_vs.glsl" "$t/unstaged/a.glsl"
expect 2 "$t/unstaged"                                           # .glsl files, no stage: not '0 files, clean'
expect 2 "$t/empty"
expect 0 --stage vertex "$t/unstaged"
printf '#version 450\nlayout(push_constant) uniform P { mat4 m; } pc;\nlayout(location = 0) in vec3 p;\nvoid main() { gl_Position = pc.m * vec4(p, 1.0); }\n' > "$t/vk.vert"
expect 0 "$t/vk.vert"                                            # Vulkan GLSL: one warning, not GL errors
"$sc" lint --no-config "$t/vk.vert" | grep -q "\[target\]" || { echo "FAIL: Vulkan message"; fails=$((fails + 1)); }
expect 0 --fail-on warning --target vulkan "$t/vk.vert"
expect 2 --target metal "$t/vk.vert"
printf 'in vec3 n;\nout vec4 c;\nvoid main() { c = vec4(n, 1.0); }\n' > "$t/nover.frag"
expect 1 "$t/nover.frag"                                         # GLSL 1.10: in/out at file scope do not compile
expect 0 --default-version "330 core" "$t/nover.frag"
expect 2 --default-version 335 "$t/nover.frag"
expect 0 --vertex "$dir/interface-input-not-written/silent_geometry.vert" \
         --geometry "$dir/interface-input-not-written/silent_geometry.geom" \
         --fragment "$dir/interface-input-not-written/silent_geometry.frag"
expect 2 --geometry "$dir/interface-input-not-written/silent_geometry.geom"
expect 0 --fail-on warning "$dir/vertex-input-location/silent_without_cases.vert"  # a lab rule: no cases, no finding
expect 1 --fail-on warning "$dir/vertex-input-location/fires.yaml"               # a case file given as a path
rm -rf "$t"
# --list-rules lists every rule with its severity.
"$sc" lint --list-rules | grep -q "^pow-unclamped-base  *warning  *pow() whose base" || { echo "FAIL: --list-rules"; fails=$((fails + 1)); }
# -o writes the report to a file.
"$sc" lint --no-config --format sarif -o /tmp/sc_lint_cli.$$.sarif "$dir/float-equality/fires.frag" >/dev/null
grep -q '"version": "2.1.0"' /tmp/sc_lint_cli.$$.sarif || { echo "FAIL: -o sarif"; fails=$((fails + 1)); }
rm -f /tmp/sc_lint_cli.$$ /tmp/sc_lint_cli.$$.sarif
[ "$fails" = 0 ] && echo "all passed"
exit "$fails"
