# The handout is the specification: a student who hands in the handout's own code
# (tests/grade/handout/, its README says what was filled in) gets every point of
# assignments/lab09.yaml. With the normal-matrix extension enabled, the handout's
# Normal = aNormal loses exactly the extension's points and the reference shaders
# keep all of them. And what run knows reaches the student: a vertex input at an
# unfed location and a uniform under another name are explained on their own line,
# a flat cube earns nothing, and a failing image names its likely cause.
source "$SOURCE_DIR/tests/e2e/lib.sh"
H="$SOURCE_DIR/tests/grade/handout"
mkdir -p "$TMP/class/handout" "$TMP/class/reference"
cp "$H"/example2*/*.vert "$H"/example2*/*.frag "$TMP/class/handout/"
cp "$SOURCE_DIR"/shaders/{lighting_scene,basic_lighting,specular,materials}.{vert,frag} "$TMP/class/reference/"
# Real-looking mistakes (each in one file of an otherwise handout submission).
for s in location2 renamed flat ambient02; do cp -r "$TMP/class/handout" "$TMP/class/$s"; done
sed -i 's/layout (location = 1) in vec3 aNormal;/layout (location = 2) in vec3 aNormal;/' "$TMP/class/location2/basic_lighting.vert"
sed -i 's/\blightPos\b/lightPosition/g' "$TMP/class/renamed/basic_lighting.frag"
sed -i 's/FragColor = vec4(result, 1.0);/FragColor = vec4(objectColor, 1.0);/' "$TMP/class/flat/basic_lighting.frag"
sed -i 's/float ambientStrength = 0.1;/float ambientStrength = 0.2;/' "$TMP/class/ambient02/specular.frag"
sed "s|\.\./cases/|$SOURCE_DIR/cases/|" "$SOURCE_DIR/assignments/lab09.yaml" >"$TMP/lab09.yaml"
sed 's/enabled: false/enabled: true/' "$TMP/lab09.yaml" >"$TMP/lab09-ext.yaml"

expect_status 0 "$SHADERCHECK" grade "$TMP/lab09.yaml" --submissions "$TMP/class" --out "$TMP/g" --jobs 2 --timeout 10
expect_status 0 "$SHADERCHECK" grade "$TMP/lab09-ext.yaml" --submissions "$TMP/class" --out "$TMP/gx" --jobs 2 \
  --timeout 10 --no-explain
python3 - "$TMP/g" "$TMP/gx" <<'PY' || fail "handout or feedback"
import csv, json, os, sys
g, gx = sys.argv[1], sys.argv[2]
rows = {r["student"]: r for r in csv.DictReader(open(os.path.join(g, "gradebook.csv"), newline=""))}
assert float(rows["handout"]["total"]) == 16, ("the handout's own code must get full marks", rows["handout"])
assert float(rows["reference"]["total"]) == 16, rows["reference"]
ext = {r["student"]: r for r in csv.DictReader(open(os.path.join(gx, "gradebook.csv"), newline=""))}
assert float(ext["reference"]["total"]) == 19 and float(ext["reference"]["normal_matrix"]) == 3, ext["reference"]
assert float(ext["handout"]["total"]) == 16 and float(ext["handout"]["normal_matrix"]) == 0, ext["handout"]

res = json.load(open(os.path.join(g, "results.json")))
S = {s["name"]: s for s in res["students"]}
def ex(student, name): return next(e for e in S[student]["exercises"] if e["name"] == name)
def case(student, name):
    return next(c for e in S[student]["exercises"] for c in e["cases"] if c["name"] == name)
# The handout draws no warning about the lab's interface (lightPos is an alias of light.position).
for e in S["handout"]["exercises"]:
    assert e["interface"] == [], (e["name"], e["interface"])
# A normal at location 2: said on the student's own line.
loc = [d["text"] for d in ex("location2", "basic_lighting")["interface"]]
assert any(t.startswith("basic_lighting.vert:3:") and "aNormal is at location 2" in t.replace("'", "")
           and "[vertex-input-location]" in t for t in loc), loc
# lightPosition where the lab sets lightPos: did you mean, at the declaration.
ren = [d["text"] for d in ex("renamed", "basic_lighting")["interface"]]
assert any(t.startswith("basic_lighting.frag:") and "did you mean 'lightPos'" in t and "[unbound-uniform]" in t
           for t in ren), ren
assert not any("yaml" in t for t in ren), ("a case file named to the student", ren)
# A flat cube earns nothing.
c = case("flat", "basic-lit-faces")
assert c["category"] == "flat" and c["points"] == 0, c
# Ambient 0.2 instead of 0.1: the cause is named as the ambient term, measured.
c = case("ambient02", "specular-highlight")
assert c["cause"]["term"] == "ambient", c.get("cause")
assert "0.2" in c["cause"]["message"], c["cause"]
# The hint follows the measured term, not brighter/darker ("check the strength 0.5 and the shininess 32").
assert "ambientStrength is 0.1" in c["reason"] and "shininess 32" not in c["reason"], c["reason"]
PY
grep -qF "Your shaders and the lab's interface" "$TMP/g/students/location2/report.md" || fail "report.md lacks the interface section"
grep -qF "likely cause (ambient)" "$TMP/g/students/ambient02/report.md" || fail "report.md lacks the cause"
grep -qF "likely cause (ambient)" "$TMP/g/students/ambient02/report.html" || fail "report.html lacks the cause"
echo "ok: the handout gets 16/16; feedback names the cause"
