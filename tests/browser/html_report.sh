# run --html in headless chromium: a batch with one failing case (sorted last in the
# input) and passing ones; tests/browser/html_report.py looks at the page.
source "$(dirname "$0")/../e2e/lib.sh"
command -v chromium >/dev/null || { echo "SKIP: chromium is not installed (scripts/deps.txt has it)"; exit 77; }
mkdir -p "$TMP/cases"
# The specular cases with absolute paths, and a copy drawn with a wrong reflect() sign.
for f in "$SOURCE_DIR"/cases/specular/*.yaml; do
  sed "s#\.\./\.\./#$SOURCE_DIR/#g" "$f" >"$TMP/cases/$(basename "$f")"
done
sed -e "s#\.\./\.\./#$SOURCE_DIR/#g" -e "s#$SOURCE_DIR/shaders/specular.frag#$E2E/shaders/reflect_sign.frag#" \
  "$SOURCE_DIR/cases/specular/specular-highlight.yaml" >"$TMP/cases/zz-reflect-sign.yaml"
grep -q reflect_sign "$TMP/cases/zz-reflect-sign.yaml" || fail "the broken copy does not use reflect_sign.frag"
expect_status 1 "$SHADERCHECK" run "$TMP/cases" --html "$TMP/report" --no-lint
expect_output "wrote $TMP/report/index.html"
size=$(python3 -c 'import struct,sys; d=open(sys.argv[1],"rb").read(24); print(struct.unpack(">I", d[16:20])[0])' \
  "$SOURCE_DIR/golden/specular-highlight.png")
shot=${SHOT_DIR:-$TMP}/html-report.png
python3 "$(dirname "$0")/html_report.py" "$TMP/report" zz-reflect-sign "$size" "$shot"
echo "ok: html report in chromium"
