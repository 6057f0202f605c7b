# lint --format sarif: every result has a region (a finding with no line points at
# line 1 and says so) and partialFingerprints that survive lines moving.
source "$(dirname "$0")/../e2e/lib.sh"
cd "$TMP"
git init -q .
cp "$SOURCE_DIR/tests/lint/shaders/float-equality/fires.frag" a.frag
cp "$SOURCE_DIR/tests/lint/shaders/missing-version/fires.frag" b.frag
printf 'uniform: [\n' >bad.yaml   # a case file that does not parse
# gone.frag does not exist: a finding on a file with no line of its own.
"$SHADERCHECK" lint a.frag b.frag gone.frag --cases bad.yaml --format sarif -o one.sarif || true
{ printf '// a line added above\n\n'; cat a.frag; } >a2.frag && mv a2.frag a.frag
"$SHADERCHECK" lint a.frag b.frag gone.frag --cases bad.yaml --format sarif -o two.sarif || true
python3 - one.sarif two.sarif <<'PY'
import json, sys
runs = [json.load(open(p))["runs"][0] for p in sys.argv[1:3]]
for run in runs:
    assert run["results"], "no results"
    for r in run["results"]:
        loc = r["locations"][0]["physicalLocation"]
        assert loc["region"]["startLine"] >= 1, r
        assert "shadercheck/v1" in r["partialFingerprints"], r
        if "reported at line 1" in r["message"]["text"]:
            assert loc["region"]["startLine"] == 1
lineless = [r for r in runs[0]["results"] if "reported at line 1" in r["message"]["text"]]
assert lineless and all(r["locations"][0]["physicalLocation"]["artifactLocation"]["uri"] == "gone.frag" for r in lineless), \
    [r["message"]["text"] for r in runs[0]["results"]]
a, b = ({(r["ruleId"], r["partialFingerprints"]["shadercheck/v1"]): r["locations"][0]["physicalLocation"]["region"]["startLine"]
         for r in run["results"] if r["locations"][0]["physicalLocation"]["artifactLocation"]["uri"] == "a.frag"} for run in runs)
assert a and set(a) == set(b), "fingerprints changed when lines moved:\n%s\n%s" % (a, b)
assert all(b[k] == a[k] + 2 for k in a), (a, b)
fps = [r["partialFingerprints"]["shadercheck/v1"] for r in runs[0]["results"]]
assert len(fps) == len(set(fps)), "two results share a fingerprint"
print("ok: %d results, each with a region and a fingerprint stable under moved lines" % len(runs[0]["results"]))
PY
echo "ok: sarif"
