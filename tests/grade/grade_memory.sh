# A submission that needs more memory than the worker's limit (a 16 MB local
# array) earns nothing with a message saying so; the other student in the batch
# is graded as usual. Where the allocation fails decides how it shows: a
# std::bad_alloc the worker catches (category memory) or an abort inside Mesa
# (category crash); both are contained.
source "$SOURCE_DIR/tests/e2e/lib.sh"
mkdir -p "$TMP/class/hog" "$TMP/class/ok"
cp "$SOURCE_DIR/shaders/specular.vert" "$SOURCE_DIR/shaders/specular.frag" "$TMP/class/ok/"
cp "$SOURCE_DIR/shaders/specular.vert" "$TMP/class/hog/"
python3 - "$SOURCE_DIR/shaders/specular.frag" "$TMP/class/hog/specular.frag" <<'PY'
import sys
src = open(sys.argv[1]).read()
src = src.replace("void main()\n{", "void main()\n{\n    float big[4000000];\n"
                  "    for (int i = 0; i < 4000000; ++i) big[i] = float(i) * FragPos.x;\n", 1)
src = src.replace("FragColor = vec4(result, 1.0);", "FragColor = vec4(result + 1e-30 * big[int(gl_FragCoord.x)], 1.0);")
open(sys.argv[2], "w").write(src)
PY
cat >"$TMP/a.yaml" <<YAML
exercises:
  - name: specular
    files: {vertex: "*.vert", fragment: "*.frag"}
    cases: [$SOURCE_DIR/cases/specular/specular-highlight.yaml]
YAML
expect_status 0 "$SHADERCHECK" grade "$TMP/a.yaml" --submissions "$TMP/class" --out "$TMP/grades" --memory-limit 1200 \
  --timeout 30 --no-lint
python3 - "$TMP/grades/results.json" <<'PY' || fail "memory hog not contained"
import json, sys
s = {x["name"]: x["exercises"][0]["cases"][0] for x in json.load(open(sys.argv[1]))["students"]}
assert s["hog"]["category"] in ("memory", "crash") and s["hog"]["points"] == 0, s["hog"]
assert "more memory" in s["hog"]["reason"], s["hog"]
assert s["ok"]["passed"], s["ok"]
PY
echo "ok: the memory hog got 0 with a message, the batch went on"
