# The command line people expect: --format github annotations, '-' for standard
# input and output, --color (and NO_COLOR, and off when piped), the progress bar
# only on a terminal, run --using (the pre-commit hook), the man page and bash
# completion.
source "$(dirname "$0")/lib.sh"
cd "$SOURCE_DIR"
basic=cases/basic_lighting/basic-lit-faces.yaml

# --format github: the compile error on the shader's own line, the failed case on its case file.
expect_status 1 "$SHADERCHECK" run "$basic" --fragment tests/e2e/shaders/compile_error.frag --format github
expect_output "::error file=tests/e2e/shaders/compile_error.frag,line=20"
expect_output "::error file=$basic,line=1,title=shadercheck COMPILE_ERROR%3A basic-lit-faces::"
grep -q "^    tests/e2e/shaders/compile_error.frag:20" "$TMP/out" && fail "github format also printed the plain diagnostic"
# Lint findings become warnings on the shader (pow without clamp in this one; the case still passes).
expect_status 0 "$SHADERCHECK" run cases/specular/specular-highlight.yaml --fragment tests/e2e/shaders/pow_no_max.frag --format github
grep -q "^::warning file=tests/e2e/shaders/pow_no_max.frag,line=[0-9]*,col=[0-9]*,title=shadercheck pow-unclamped-base::" "$TMP/out" \
  || { cat "$TMP/out"; fail "no lint warning annotation"; }
expect_status 2 "$SHADERCHECK" run "$basic" --format yaml
expect_output "unknown --format 'yaml'"

# --json -: the report is standard output, the console lines go to standard error.
"$SHADERCHECK" run "$basic" --json - >"$TMP/r.json" 2>"$TMP/err"
python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); assert r["summary"]["passed"] == 1, r["summary"]' "$TMP/r.json"
grep -q "^PASS: basic-lit-faces" "$TMP/err" || fail "the console lines did not go to standard error"
"$SHADERCHECK" run "$basic" --junit - 2>/dev/null | python3 -c 'import sys, xml.dom.minidom as m; m.parseString(sys.stdin.read())'
expect_status 2 "$SHADERCHECK" run "$basic" --json - --junit -

# render -o -: the PNG on standard output, the same bytes as -o FILE.
"$SHADERCHECK" render "$basic" -o - >"$TMP/stdout.png" 2>"$TMP/err" || { cat "$TMP/err"; fail "render -o -"; }
"$SHADERCHECK" render "$basic" -o "$TMP/file.png" >/dev/null
cmp -s "$TMP/stdout.png" "$TMP/file.png" || fail "render -o - differs from render -o FILE"
head -c 8 "$TMP/stdout.png" | od -An -tx1 | grep -q "89 50 4e 47 0d 0a 1a 0a" || fail "render -o - is not a PNG"
"$SHADERCHECK" render "$basic" -o - --type exr 2>/dev/null >"$TMP/stdout.exr"
head -c 4 "$TMP/stdout.exr" | od -An -tx1 | grep -q "76 2f 31 01" || fail "render -o - --type exr is not an EXR"

# lint -: standard input, named by --stdin-filename in every message.
expect_status 1 sh -c "\"$SHADERCHECK\" lint - --stdin-filename shaders/mine.frag < tests/e2e/shaders/compile_error.frag"
expect_output "shaders/mine.frag:20:"
grep -q "shadercheck-lint-" "$TMP/out" && fail "lint - leaked its temporary file name"
expect_status 0 sh -c "\"$SHADERCHECK\" lint - --stage vertex < shaders/materials.vert"
expect_status 2 "$SHADERCHECK" lint shaders/materials.vert --stdin-filename x.frag
expect_output "--stdin-filename goes with '-'"
"$SHADERCHECK" lint --format json -o - tests/e2e/shaders/compile_error.frag >"$TMP/lint.json" || true
python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$TMP/lint.json" || fail "lint -o - is not JSON"

# Colour: never when piped (auto), always on request, and NO_COLOR in a terminal.
esc=$(printf '\033[')
"$SHADERCHECK" lint tests/e2e/shaders/compile_error.frag >"$TMP/plain" 2>&1 || true
grep -qF "$esc" "$TMP/plain" && fail "colour when piped"
"$SHADERCHECK" lint --color=always tests/e2e/shaders/compile_error.frag >"$TMP/color" 2>&1 || true
grep -qF "${esc}1;31merror:" "$TMP/color" || fail "no red error with --color=always"
grep -qF "${esc}1;32m" "$TMP/color" || fail "no green caret with --color=always"
[ "$(sed "s/$esc[0-9;]*m//g" "$TMP/color")" = "$(cat "$TMP/plain")" ] || fail "--color=always changes the text, not only its colour"
expect_status 2 "$SHADERCHECK" lint --color=sometimes tests/e2e/shaders/compile_error.frag
# In a terminal (script(1) gives the command a pty): colour, unless NO_COLOR.
TERM=xterm script -qec "\"$SHADERCHECK\" lint tests/e2e/shaders/compile_error.frag" /dev/null >"$TMP/tty" || true
grep -qF "$esc" "$TMP/tty" || fail "no colour on a terminal"
NO_COLOR=1 TERM=xterm script -qec "\"$SHADERCHECK\" lint tests/e2e/shaders/compile_error.frag" /dev/null >"$TMP/tty" || true
grep -qF "$esc" "$TMP/tty" && fail "colour on a terminal despite NO_COLOR"
TERM=xterm script -qec "\"$SHADERCHECK\" run $basic --fragment tests/e2e/shaders/compile_error.frag" /dev/null >"$TMP/tty" || true
grep -qF "${esc}1;31mCOMPILE_ERROR" "$TMP/tty" || fail "run: no coloured verdict on a terminal"

# Progress: a bar on a terminal for mutate, nothing when piped (and none with -q).
mut=(mutate --cases "$basic" --shader basic_lighting.frag --min-score 0 -j 2)
"$SHADERCHECK" "${mut[@]}" >"$TMP/out" 2>"$TMP/err" || { cat "$TMP/out" "$TMP/err"; fail "mutate"; }
grep -q $'\r' "$TMP/err" && fail "mutate drew a progress bar when piped"
TERM=xterm script -qec "\"$SHADERCHECK\" ${mut[*]}" /dev/null >"$TMP/tty" || true
grep -q '\] [0-9]*/[0-9]*  ETA' "$TMP/tty" || { cat "$TMP/tty"; fail "mutate drew no progress bar on a terminal"; }
TERM=xterm script -qec "\"$SHADERCHECK\" ${mut[*]} -q" /dev/null >"$TMP/tty" || true
grep -q 'ETA' "$TMP/tty" && fail "mutate -q drew a progress bar"

# run --using: only the cases that draw with the changed shader (the pre-commit hook).
expect_status 0 "$SHADERCHECK" run cases --using shaders/materials.frag
n=$(grep -rl 'materials.frag' cases --include='*.yaml' | wc -l)  # the cases that draw with it, wherever they live
expect_output "$n passed, 0 failed ($n cases"
expect_status 0 "$SHADERCHECK" run cases --using shaders/does-not-draw.frag
expect_output "no case draws with shaders/does-not-draw.frag: nothing to run"

# The man page (help2man) has every command; bash completion completes commands and options.
man=${BUILD_DIR:-}/man/shadercheck.1.gz
if [ -f "$man" ]; then
  zcat "$man" >"$TMP/man"
  for c in run bless render lint grade verify-golden mutate sweep; do
    grep -q "^\.SS \"$c\"" "$TMP/man" || fail "the man page has no section for $c"
  done
  grep -qE -- '(\\-|-){2}html' "$TMP/man" || fail "the man page lacks --html"
fi
bin_dir=$(dirname "$SHADERCHECK")
complete_words() {  # complete_words WORD...: what bash completion offers for the last word
  PATH="$bin_dir:$PATH" bash -c 'shopt -s extglob; source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _shadercheck; printf "%s\n" "${COMPREPLY[@]}"' \
    _ "$SOURCE_DIR/editors/shadercheck.bash-completion" "$@"
}
grep -qx run <<<"$(complete_words shadercheck ru)" || fail "completion: no 'run' for 'ru'"
grep -qx -- --html <<<"$(complete_words shadercheck run --ht)" || fail "completion: no --html for run"
grep -qx always <<<"$(complete_words shadercheck lint --color "")" || fail "completion: no values for --color"
grep -qx mutate <<<"$(complete_words shadercheck help mu)" || fail "completion: no 'mutate' after help"
echo "ok: cli wiring"
