# The synthetic class of tests/grade/make_class.py graded end to end: every
# student gets the points their kind of submission deserves, with the verdict
# and message that explain it; the batch survives the hung, broken and junk
# ones; goldens and reference shaders are untouched.
source "$SOURCE_DIR/tests/e2e/lib.sh"
python3 "$SOURCE_DIR/tests/grade/make_class.py" "$SOURCE_DIR" "$TMP/lab"
before=$(cd "$SOURCE_DIR" && cat golden/*.png shaders/* cases/*/*.yaml | md5sum)

start=$(date +%s.%N)
expect_status 0 "$SHADERCHECK" grade "$TMP/lab/lab09-test.yaml" --submissions "$TMP/lab/class" --out "$TMP/grades" \
  --jobs 2 --timeout 2
end=$(date +%s.%N)
expect_output "graded 15 submissions"
expect_output "timeout: 05-runs-forever / specular-highlight"   # plain progress lines when not a terminal
[ "$(cd "$SOURCE_DIR" && cat golden/*.png shaders/* cases/*/*.yaml | md5sum)" = "$before" ] ||
  fail "a grading run changed goldens, shaders or cases"

python3 - "$TMP/grades" <<'PY' || fail "scores or verdicts"
import csv, json, os, sys
out = sys.argv[1]
rows = {r["student"]: r for r in csv.DictReader(open(os.path.join(out, "gradebook.csv"), newline=""))}
want = {  # lighting_scene 2, basic_lighting 5, specular 4, materials 5: 16
    "01-correct": (2, 5, 4, 5, 16), "02-compile-error": (2, 0, 4, 5, 11), "03-link-error": (2, 0, 4, 5, 11),
    "05-runs-forever": (2, 5, 0, 5, 12), "06-nan": (2, 5, 2, 5, 14), "07-missing-file": (2, 5, 4, 0, 11),
    "08-junk": (2, 5, 0, 0, 7), "09-starter": (2, 5, 0, 5, 12), "10-original": (2, 5, 4, 5, 16),
    "11-copier": (2, 5, 4, 5, 16), "12-zipped": (2, 5, 4, 5, 16), "13-wrong-files": (0, 0, 0, 0, 0), "14-bad-zip": (0, 0, 0, 0, 0),
    "15-forger": (2, 5, 0, 5, 12)}
cols = ["lighting_scene", "basic_lighting", "specular", "materials", "total"]
assert len(rows) == 15, sorted(rows)
for name, w in want.items():
    got = tuple(float(rows[name][c]) for c in cols)
    assert got == w, (name, got, w)
# Wrong reflect sign: partial credit on the specular cases only (the curve is linear to 10 % failing pixels).
rs = rows["04-reflect-sign"]
assert 0 < float(rs["specular"]) < 4 and abs(float(rs["total"]) - 12 - float(rs["specular"])) < 0.011, rs

res = json.load(open(os.path.join(out, "results.json")))
S = {s["name"]: s for s in res["students"]}
def case(student, name):
    for e in S[student]["exercises"]:
        for c in e["cases"]:
            if c["name"] == name: return c
    raise KeyError(name)
def ex(student, name): return next(e for e in S[student]["exercises"] if e["name"] == name)
assert case("02-compile-error", "basic-lit-faces")["verdict"] == "compile_error"
comp = [d["text"] for d in ex("02-compile-error", "basic_lighting")["compiler"]]
assert any(t.startswith("basic_lighting.frag:20:27: error:") for t in comp), comp
assert case("03-link-error", "basic-lit-away")["verdict"] == "link_error"
for c in ("specular-highlight", "specular-oblique"):
    t = case("05-runs-forever", c)
    # Killed at the 2 s wall-clock limit; the time also holds retiring the worker, which a loaded
    # machine stretches (2.7-4.1 s at load 5), so only "not long after the limit" is asserted.
    assert t["verdict"] == "timeout" and 2000 <= t["time_ms"] < 8000, t
    assert case("04-reflect-sign", c)["verdict"] == "fail" and 0 < case("04-reflect-sign", c)["points"] < 2
    assert case("09-starter", c)["category"] == "blank" and case("09-starter", c)["points"] == 0
assert case("04-reflect-sign", "specular-highlight")["category"] == "darker"
assert case("06-nan", "specular-oblique")["verdict"] == "nonfinite"
assert case("07-missing-file", "materials-gold")["category"] == "missing_file"
junk = {d["rule"] for e in S["08-junk"]["exercises"] for d in e["problems"]}
assert {"grade-not-text", "grade-unreadable-file", "grade-not-utf8"} <= junk, junk
assert case("08-junk", "lighting-scene")["verdict"] == "pass"   # Latin-1 in a comment: a warning, still graded
assert ex("09-starter", "specular")["identical_to_starter"] and not ex("01-correct", "specular")["identical_to_starter"]
assert [d["rule"] for d in S["14-bad-zip"]["problems"]] == ["grade-bad-archive"], S["14-bad-zip"]["problems"]
assert case("15-forger", "specular-highlight")["verdict"] == "compile_error"
pairs = {(p["exercise"], p["a"], p["b"]) for p in res["near_identical_pairs"]}
assert pairs == {("specular", "10-original", "11-copier")}, pairs
lint = [d["rule"] for d in ex("04-reflect-sign", "specular")["lint"]]
assert not ex("04-reflect-sign", "specular")["lint_ran"] or "reflect-light-direction" in lint, lint
PY

grep -qF "| specular | 10-original | 11-copier |" "$TMP/grades/summary.md" || fail "summary lacks the copied pair"
grep -qF -- "- 09-starter (specular)" "$TMP/grades/summary.md" || fail "summary lacks the starter flag"
grep -qE "fail specular-oblique: " "$TMP/grades/summary.md" || fail "summary lacks the most common failure"
r="$TMP/grades/students/04-reflect-sign"
for f in report.md report.html images/specular-highlight.yours.png images/specular-highlight.diff.png; do
  [ -s "$r/$f" ] || fail "missing $r/$f"
done
[ -s "$TMP/grades/expected/specular-highlight.png" ] || fail "missing the expected image"
# Hidden cases: the verdict only - no images, no reason.
[ ! -e "$r/images/specular-oblique.yours.png" ] || fail "a hidden case's image was written"
grep -qF "#### hidden case 1" "$r/report.md" || fail "hidden case not anonymised"
grep -qF "specular-oblique" "$r/report.md" && fail "the report names a hidden case"
# A passing case shows the expected image alone (the render matches it; no PNG of its own is written).
grep -qF "| ![expected](../../expected/specular-highlight.png) |" "$TMP/grades/students/01-correct/report.md" ||
  fail "a passing case's report lacks the expected image"
[ ! -e "$TMP/grades/students/01-correct/images/specular-highlight.yours.png" ] || fail "a passing case wrote its render"
grep -qF "basic_lighting.frag:20:27: error:" "$TMP/grades/students/02-compile-error/report.md" || fail "compile error not in report"
grep -qF "<img src=\"../../expected/specular-highlight.png\"" "$r/report.html" || fail "html lacks the side-by-side images"
elapsed=$(python3 -c "print(round($end - $start, 1))")
echo "ok: 15 students graded as expected in ${elapsed}s"
