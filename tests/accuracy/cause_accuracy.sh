# How often the named cause is the true one (docs/GRADING.md, "Which term is wrong"):
# every wrong corpus shader carries its true cause as `// cause: TERM`; it is run on
# its example's cases with `run --explain`, and the cause named for the shader is
# the term most of its failing cases name (cause-TERM notes; cause-none = "no
# single likely cause"). When the image cannot tell several mistakes apart the note
# names them all ("likely cause (specular; or reflection)"): the figure counts the
# first-named term (strict) and whether the named terms include the true one.
# Prints one line per shader and both figures; fails below 90 % (named terms
# include the true one), or when a failing image's report names no cause and does
# not say that none is close.  $SHADERCHECK and $SOURCE_DIR are set by ctest; run by hand:
#   SHADERCHECK=build/shadercheck-engine SOURCE_DIR=. bash tests/accuracy/cause_accuracy.sh
source "$SOURCE_DIR/tests/e2e/lib.sh"
CORPUS="$SOURCE_DIR/tests/accuracy/corpus"
: >"$TMP/rows"
for shader in "$CORPUS"/*/fail/*.frag "$CORPUS"/*/fail/*.vert; do
  label=$(sed -n 's|^// cause: ||p' "$shader" | head -1)
  [ -n "$label" ] || fail "$shader has no '// cause:' label"
  example=$(basename "$(dirname "$(dirname "$shader")")")
  stage=--fragment; [ "${shader##*.}" = vert ] && stage=--vertex
  out="$TMP/$(basename "$shader").json"
  "$SHADERCHECK" run "$SOURCE_DIR/cases/$example" $stage "$shader" --explain --no-lint -j2 -q --json "$out" \
    >/dev/null 2>&1 || true
  python3 - "$out" "$label" "${shader#$CORPUS/}" >>"$TMP/rows" <<'PY'
import collections, json, re, sys
cases = json.load(open(sys.argv[1]))["cases"]
named, silent, alts = collections.Counter(), 0, collections.Counter()
failing = [c for c in cases if c["verdict"] == "fail"]
for c in failing:
    causes = [d["rule"][6:] for d in c.get("diagnostics", []) if d["rule"].startswith("cause-")]
    if not causes: silent += 1
    for t in causes: named[t] += 1
    for d in c.get("diagnostics", []):
        m = re.match(r"likely cause \(([^)]*)\)", d["message"]) if d["rule"].startswith("cause-") else None
        if m:
            for t in m.group(1).split("; or "): alts[t] += 1
found = collections.Counter({t: n for t, n in named.items() if t != "none"})
verdicts = sorted({c["verdict"] for c in cases if c["verdict"] != "pass"})
term = found.most_common(1)[0][0] if found else ("none" if failing else "-".join(verdicts) or "pass")
print(f"{sys.argv[3]}\t{sys.argv[2]}\t{term}\t{silent}\t{','.join(sorted(alts))}")
PY
done
python3 - "$TMP/rows" <<'PY'
import sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1])]
measured = [r for r in rows if r[2] not in ("nonfinite",)]
strict = [r for r in measured if r[1] == r[2]]
right = [r for r in measured if r[1] == r[2] or r[1] in r[4].split(",")]
none = [r for r in measured if r[2] == "none"]
wrong = [r for r in measured if r not in right and r[2] != "none"]
for r in rows:
    ok = r in right
    mark = "ok   " if ok else ("none " if r[2] == "none" else ("n/a  " if r[2] == "nonfinite" else "WRONG"))
    print(f"{mark} {r[0]}: labelled {r[1]}, named {r[2]}" + (f" (all named: {r[4]})" if r[4] and r[4] != r[2] else ""))
silent = sum(int(r[3]) for r in rows)
share = 100.0 * len(right) / len(measured)
print(f"cause named right for {len(right)} of {len(measured)} labelled wrong shaders ({share:.1f} %; "
      f"first-named term alone: {len(strict)}, {100.0 * len(strict) / len(measured):.1f} %); "
      f"{len(none)} say no single cause is close, {len(wrong)} name a wrong one; "
      f"{len(rows) - len(measured)} give NaN/Inf (the report names pow() of a negative base instead)")
assert silent == 0, f"{silent} failing images have neither a cause nor 'no single likely cause'"
assert share >= 90, "fewer than 90 % of the labelled mistakes are named right"
PY
