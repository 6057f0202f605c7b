# --gradescope: one submission from the autograder's folder, results.json in
# Gradescope's shape (../shared/design/grading.md), paths moved for the test by
# option and by environment.
source "$SOURCE_DIR/tests/e2e/lib.sh"
python3 "$SOURCE_DIR/tests/grade/make_class.py" "$SOURCE_DIR" "$TMP/lab"
A="$TMP/lab/lab09-test.yaml"
expect_status 0 "$SHADERCHECK" grade "$A" --gradescope --submission-dir "$TMP/lab/class/04-reflect-sign" \
  --results-file "$TMP/results/results.json" --timeout 2
expect_output "wrote $TMP/results/results.json"
SHADERCHECK_GRADESCOPE_SUBMISSION="$TMP/lab/class/02-compile-error" SHADERCHECK_GRADESCOPE_RESULTS="$TMP/r2/results.json" \
  expect_status 0 "$SHADERCHECK" grade "$A" --gradescope --timeout 2
python3 - "$TMP/results/results.json" "$TMP/r2/results.json" <<'PY' || fail "results.json is not in Gradescope's shape"
import json, sys
VIS = {"hidden", "after_due_date", "after_published", "visible"}
for path, want_total in ((sys.argv[1], None), (sys.argv[2], 11.0)):
    j = json.load(open(path))
    assert isinstance(j["score"], (int, float)) and j["visibility"] in VIS and j["stdout_visibility"] in VIS
    assert isinstance(j["output"], str) and j["tests"]
    total = 0
    for t in j["tests"]:
        assert isinstance(t["name"], str) and t["name"]
        assert isinstance(t["score"], (int, float)) and isinstance(t["max_score"], (int, float))
        assert 0 <= t["score"] <= t["max_score"] or t["max_score"] == 0
        assert t["status"] in ("passed", "failed") and t["output_format"] == "md" and t["visibility"] in VIS
        assert isinstance(t["output"], str)
        if t["visibility"] == "hidden":
            assert "points" not in t["output"] and "![" not in t["output"], t
        total += t["score"]
    assert abs(total - j["score"]) < 0.02, (total, j["score"])
    if want_total is not None: assert j["score"] == want_total, j["score"]
r = json.load(open(sys.argv[1]))
t = {x["name"]: x for x in r["tests"]}
assert t["specular: specular-highlight"]["status"] == "failed" and 0 < t["specular: specular-highlight"]["score"] < 2
assert t["specular: specular-oblique"]["visibility"] == "hidden"
assert 12 < r["score"] < 16
c = {x["name"]: x for x in json.load(open(sys.argv[2]))["tests"]}["basic_lighting: basic-lit-faces"]
assert c["status"] == "failed" and "basic_lighting.frag:20:27: error:" in c["output"], c
PY
echo "ok: Gradescope results.json"
