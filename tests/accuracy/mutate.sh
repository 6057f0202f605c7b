# mutate on a small suite with known survivors: the score is below 100 %, the
# survivors are reported with their edit and location, unobservable mutants only
# with a proof that holds for every scene, and the JSON report agrees. Then the
# shipped suite reaches 100 %.
source "$SOURCE_DIR/tests/e2e/lib.sh"
SUITE="$SOURCE_DIR/tests/accuracy/suites/known_survivor"
expect_status 1 "$SHADERCHECK" mutate --cases "$SUITE" --shader specular.frag -j2 --json "$TMP/m.json"
expect_output 'SURVIVED: '
expect_output 'specular.frag:26:58: [scale-literal] `32.0` -> `35.2`'
expect_output 'specular.frag:26:58: [scale-literal] `32.0` -> `28.8`'
# normalize(Normal) renders alike on this suite's one scene, but a scaled cube shows it: a survivor, not "unobservable".
expect_output 'specular.frag:18:17: [drop-call] `normalize(Normal)` -> `(Normal)`'
expect_output 'UNOBSERVABLE: '
expect_output 'hint: equivalent: '
expect_output 'hint: '
expect_output 'mutation score: '
python3 - "$TMP/m.json" <<'PY' || fail "JSON report"
import json, sys
r = json.load(open(sys.argv[1]))
surv = {(m["line"], m["column"], m["after"]) for m in r["mutants"] if m["status"] == "survived"}
assert (26, 58, "35.2") in surv and (26, 58, "28.8") in surv, surv
assert r["survived"] == len(surv) and r["killed"] > 0 and r["unobservable"] >= 1, r
assert (18, 17, "(Normal)") in surv, surv
for m in r["mutants"]:
    if m["status"] == "unobservable": assert m["hint"].startswith("equivalent: "), m
assert abs(r["score"] - 100.0 * r["killed"] / (r["killed"] + r["survived"])) < 1e-9
assert not r["reference_failures"]
for m in r["mutants"]:
    assert m["op"] in {"drop-call", "negate-arg", "swap-args", "swap-uniform", "swap-direction", "drop-term",
                       "scale-literal", "swap-sub", "drop-factor", "const-vector", "exponent", "view-space",
                       "add-normalize", "clamp-sum"}, m
    if m["status"] in ("survived", "unobservable"): assert m["hint"], m
PY
# --min-score below the suite's score passes.
expect_status 0 "$SHADERCHECK" mutate --cases "$SUITE" --shader specular.frag -j2 --min-score 50
# The shipped suites kill every observable mutant.
expect_status 0 "$SHADERCHECK" mutate --cases "$SOURCE_DIR/cases" -j2
expect_output ' 0 survived'
echo "ok: mutate"
