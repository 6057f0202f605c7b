# The shipped cases through each backend, --renderer osmesa and --renderer egl:
# every case passes on both, with the same verdicts, metrics and fingerprint, and
# (OSMesa and EGL reach the same llvmpipe) renders that are the same bytes. An
# alternate golden keyed by renderer applies on both. Skipped (77) unless both
# backends work here ($RENDER_PROBE says which do).
source "$(dirname "$0")/lib.sh"
: "${RENDER_PROBE:?set by ctest}"
"$RENDER_PROBE" >"$TMP/probe" || true
for b in osmesa egl; do
  grep -q "^backend $b ok" "$TMP/probe" || { cat "$TMP/probe"; echo "SKIP: backend $b does not work here"; exit 77; }
done
cat "$TMP/probe"

for b in osmesa egl; do
  expect_status 0 "$SHADERCHECK" run "$SOURCE_DIR/cases" --renderer "$b" --json "$TMP/$b.json" --out "$TMP/out-$b"
done
python3 - "$TMP/osmesa.json" "$TMP/egl.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["renderer_spec"] == "osmesa" and b["renderer_spec"] == "egl", (a["renderer_spec"], b["renderer_spec"])
ca = {c["name"]: c for c in a["cases"]}
cb = {c["name"]: c for c in b["cases"]}
assert ca.keys() == cb.keys() and len(ca) >= 12, (sorted(ca), sorted(cb))
for n in sorted(ca):
    x, y = ca[n], cb[n]
    assert x["backend"] == "osmesa" and y["backend"] == "egl", (n, x["backend"], y["backend"])
    assert x["verdict"] == y["verdict"] == "pass", (n, x["verdict"], y["verdict"])
    # One fingerprint for both: goldens keyed by renderer text select alike.
    assert x["renderer"] == y["renderer"] and x["renderer"], (n, x["renderer"], y["renderer"])
    assert x["metrics"] == y["metrics"] and x["message"] == y["message"], (n, x["metrics"], y["metrics"])
print("same verdicts, metrics and fingerprint for %d cases: %s" % (len(ca), next(iter(ca.values()))["renderer"]))
PY
# Same bits: PNG bytes are reproducible (no time stamp), so equal renders are equal files.
(cd "$TMP/out-osmesa" && sha256sum *.png) >"$TMP/osmesa.sha"
(cd "$TMP/out-egl" && sha256sum *.png) >"$TMP/egl.sha"
[ "$(wc -l <"$TMP/osmesa.sha")" -ge 12 ] || fail "too few renders in --out"
diff "$TMP/osmesa.sha" "$TMP/egl.sha" >&2 ||
  fail "OSMesa and EGL renders differ: update docs/stability.md (OSMesa vs EGL) if that is expected"
echo "ok: $(wc -l <"$TMP/osmesa.sha") renders identical through OSMesa and EGL"

# An alternate keyed to this renderer (its GL_RENDERER text) is chosen on both
# backends; the main golden here is another case's, so only the alternate passes.
fp_key=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["cases"][0]["renderer"].split(" (")[0].split(";")[0])' "$TMP/egl.json")
sed -e "s|\.\./\.\./shaders/|$SOURCE_DIR/shaders/|g" \
    -e "s|^golden: .*|golden: $SOURCE_DIR/golden/specular-oblique.png\nalternates:\n  - {file: $SOURCE_DIR/golden/specular-highlight.png, renderer: \"$fp_key\"}|" \
    "$SOURCE_DIR/cases/specular/specular-highlight.yaml" >"$TMP/keyed.yaml"
for b in osmesa egl; do
  expect_status 0 "$SHADERCHECK" run "$TMP/keyed.yaml" --renderer "$b" --json "$TMP/keyed-$b.json"
  grep -q '"message": ".*golden/specular-highlight.png' "$TMP/keyed-$b.json" ||
    { cat "$TMP/keyed-$b.json" >&2; fail "$b: the keyed alternate did not decide the verdict"; }
done
sed -i "s|renderer: \"$fp_key\"|renderer: \"no-such-renderer\"|" "$TMP/keyed.yaml"
for b in osmesa egl; do expect_status 1 "$SHADERCHECK" run "$TMP/keyed.yaml" --renderer "$b"; done
echo "ok: an alternate keyed to '$fp_key' applies through both backends"
