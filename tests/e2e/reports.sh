# --json has the documented fields; --junit is well-formed XML with the right
# counts; --out gets renders and, for failures only, difference images.
source "$(dirname "$0")/lib.sh"
expect_status 1 "$SHADERCHECK" run "$SOURCE_DIR/cases/specular" --fragment "$E2E/shaders/reflect_sign.frag" \
  --json "$TMP/r.json" --junit "$TMP/r.xml" --out "$TMP/out-dir"
n=$(find "$SOURCE_DIR/cases/specular" -name '*.yaml' | wc -l)
python3 - "$TMP/r.json" "$TMP/r.xml" "$n" <<'PY'
import json, sys, xml.dom.minidom
n = int(sys.argv[3])
r = json.load(open(sys.argv[1]))
assert set(r) == {"renderer_spec", "cases", "summary"}, r.keys()
assert r["renderer_spec"] == "auto", r["renderer_spec"]
for c in r["cases"]:
    for k in ("name", "file", "verdict", "message", "metrics", "time_ms", "renderer", "backend"):
        assert k in c, k
    assert c["backend"] in ("osmesa", "egl"), c["backend"]
    m = c["metrics"]
    assert c["verdict"] == "fail"
    for k in ("value", "x", "y", "channel"):
        assert k in m["max_error"], k
    for k in ("failing_pixels", "rmse", "psnr"):
        assert k in m, k
    assert m["failing_pixels"] > m["allowed_failing_pixels"]
assert r["summary"]["total"] == n and r["summary"]["failed"] == n, r["summary"]
doc = xml.dom.minidom.parse(sys.argv[2])
suite = doc.getElementsByTagName("testsuite")[0]
assert suite.getAttribute("tests") == str(n) and suite.getAttribute("failures") == str(n), suite.toxml()[:300]
assert len(doc.getElementsByTagName("failure")) == n
PY
for n in specular-highlight specular-oblique; do
  [ -f "$TMP/out-dir/$n.png" ] || fail "no render for $n"
  [ -f "$TMP/out-dir/$n.diff.png" ] || fail "no diff for $n"
done
expect_status 0 "$SHADERCHECK" run "$SOURCE_DIR/cases/specular" --out "$TMP/out2"
[ -f "$TMP/out2/specular-highlight.png" ] || fail "no render on pass"
ls "$TMP/out2" | grep -q diff && fail "diff image written for a passing case"
echo "ok: reports"
