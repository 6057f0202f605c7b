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
FORMATS = {"text", "html", "simple_format", "md", "ansi"}
# Gradescope's documented keys ("Autograder Specifications", results.json): nothing else may appear.
TOP = {"score", "execution_time", "output", "output_format", "test_output_format", "test_name_format",
       "visibility", "stdout_visibility", "extra_data", "tests", "leaderboard"}
TEST = {"score", "max_score", "status", "name", "name_format", "number", "output", "output_format", "tags",
        "visibility", "extra_data"}
for path, want_total in ((sys.argv[1], None), (sys.argv[2], 11.0)):
    j = json.load(open(path))
    assert isinstance(j["score"], (int, float)) and j["visibility"] in VIS and j["stdout_visibility"] in VIS
    assert isinstance(j["output"], str) and j["tests"]
    assert set(j) <= TOP, set(j) - TOP
    assert isinstance(j["execution_time"], int) and j["execution_time"] >= 0, j.get("execution_time")
    assert j["output_format"] in FORMATS
    total = 0
    for t in j["tests"]:
        assert set(t) <= TEST, set(t) - TEST
        assert isinstance(t["name"], str) and t["name"]
        assert isinstance(t["score"], (int, float)) and isinstance(t["max_score"], (int, float))
        assert 0 <= t["score"] <= t["max_score"] or t["max_score"] == 0
        assert t["status"] in ("passed", "failed") and t["output_format"] == "html" and t["visibility"] in VIS
        assert isinstance(t["output"], str)
        if t["visibility"] == "hidden":
            assert "points" not in t["output"] and "<img" not in t["output"], t
        total += t["score"]
    assert abs(total - j["score"]) < 0.02, (total, j["score"])
    if want_total is not None: assert j["score"] == want_total, j["score"]
r = json.load(open(sys.argv[1]))
t = {x["name"]: x for x in r["tests"]}
assert t["specular: specular-highlight"]["status"] == "failed" and 0 < t["specular: specular-highlight"]["score"] < 2
assert t["specular: specular-oblique"]["visibility"] == "hidden"
assert 12 < r["score"] < 16
# The student sees expected | yours | difference inline (Gradescope shows no files).
out = t["specular: specular-highlight"]["output"]
assert out.count('<img src="data:image/png;base64,') == 3, out[:400]
assert "likely cause" in out or "no single likely cause" in out, out[:2000]
c = {x["name"]: x for x in json.load(open(sys.argv[2]))["tests"]}["basic_lighting: basic-lit-faces"]
assert c["status"] == "failed" and "basic_lighting.frag:20:27: error:" in c["output"], c
PY

# The autograder package: setup.sh, run_autograder, the assignment, its cases, shaders and goldens;
# its run_autograder grades a submission into results.json (the binary given instead of a build).
bash "$SOURCE_DIR/scripts/gradescope_package.sh" "$TMP/autograder.zip" >/dev/null
mkdir -p "$TMP/pkg" && (cd "$TMP/pkg" && python3 -m zipfile -e "$TMP/autograder.zip" .)
for f in setup.sh run_autograder CMakeLists.txt scripts/deps.txt assignments/lab09.yaml harness/CMakeLists.txt \
         cases/specular/specular-highlight.yaml shaders/specular.frag golden/specular-highlight.png; do
  [ -s "$TMP/pkg/$f" ] || fail "the package lacks $f"
done
# The package's sources configure on their own (what setup.sh runs first on Gradescope).
cmake -S "$TMP/pkg" -B "$TMP/pkg-build" -G Ninja -DBUILD_TESTING=OFF -Wno-dev >"$TMP/pkg-configure.log" 2>&1 ||
  { tail -n 20 "$TMP/pkg-configure.log"; fail "the autograder package's sources do not configure"; }
(cd "$TMP/pkg" && bash scripts/setup.sh --packages build) | grep -qx glslang-dev ||
  fail "the package's setup.sh would not name the build's packages"
python3 -c "import zipfile,sys; z=zipfile.ZipFile(sys.argv[1]); assert (z.getinfo('run_autograder').external_attr >> 16) & 0o111" \
  "$TMP/autograder.zip" || fail "run_autograder is not executable in the package"
SHADERCHECK_BIN="$SHADERCHECK" SHADERCHECK_GRADESCOPE_SUBMISSION="$TMP/lab/class/01-correct" \
  SHADERCHECK_GRADESCOPE_RESULTS="$TMP/r3/results.json" bash "$TMP/pkg/run_autograder" >/dev/null 2>&1 ||
  fail "run_autograder failed"
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['score'] == 16, j['score']" "$TMP/r3/results.json" ||
  fail "the packaged autograder did not give the correct submission full marks"
echo "ok: Gradescope results.json and autograder package"
