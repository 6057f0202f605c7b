# editors/problem-matcher.json (GitHub Actions; VS Code's tasks.json has the same
# pattern) against real output of the binary: every error and warning line of
# `shadercheck lint` and `shadercheck run` is matched with its file, line, column,
# severity, message and rule id, and nothing else is.
source "$(dirname "$0")/../e2e/lib.sh"
cd "$SOURCE_DIR"
"$SHADERCHECK" lint tests/e2e/shaders/compile_error.frag tests/lint/shaders/float-equality/fires.frag \
  tests/lint/shaders/pow-unclamped-base --format text >"$TMP/lint.txt" 2>&1 || true
"$SHADERCHECK" lint tests/e2e/shaders/compile_error.frag tests/lint/shaders/float-equality/fires.frag \
  tests/lint/shaders/pow-unclamped-base --format json >"$TMP/lint.json" 2>/dev/null || true
"$SHADERCHECK" run cases/basic_lighting/basic-lit-faces.yaml cases/specular/specular-highlight.yaml \
  --fragment tests/e2e/shaders/pow_no_max.frag >"$TMP/run.txt" 2>&1 || true
"$SHADERCHECK" run cases/basic_lighting/basic-lit-faces.yaml cases/specular/specular-highlight.yaml \
  --fragment tests/e2e/shaders/pow_no_max.frag --json - 2>/dev/null >"$TMP/run.json" || true
python3 - "$SOURCE_DIR/editors" "$TMP" <<'PY'
import json, os, re, sys
editors, tmp = sys.argv[1], sys.argv[2]
gh = json.load(open(os.path.join(editors, "problem-matcher.json")))["problemMatcher"]
assert len(gh) == 1 and gh[0]["owner"] == "shadercheck"
pat = gh[0]["pattern"][0]
vs = json.load(open(os.path.join(editors, "vscode-tasks.json")))
for task in vs["tasks"]:
    p = task["problemMatcher"]["pattern"]
    assert p == pat, "VS Code's pattern differs from the GitHub matcher's: %s" % task["label"]
rx = re.compile(pat["regexp"])  # the JavaScript pattern is also valid Python here

def matches(path):
    out = []
    for line in open(path, encoding="utf-8"):
        m = rx.match(line.rstrip("\n"))
        if m:
            g = lambda k: m.group(pat[k]) if pat.get(k) else None
            out.append((g("file"), int(g("line")), int(g("column") or 0), g("severity"), g("message"), g("code")))
    return out

def expected(diags):
    return [(d["file"], d["line"], d["column"], d["severity"], d["message"], d["rule"] or None)
            for d in diags if d["line"] > 0 and d["severity"] in ("error", "warning")]

lint = json.load(open(os.path.join(tmp, "lint.json")))["diagnostics"]
want = expected(lint)
got = matches(os.path.join(tmp, "lint.txt"))
assert want, "the lint run found nothing to match"
assert sorted(got) == sorted(want), "lint:\n got  %s\n want %s" % (got, want)
assert any(w[3] == "error" for w in want) and any(w[3] == "warning" for w in want)
print("ok: lint: %d findings matched exactly" % len(got))

run = json.load(open(os.path.join(tmp, "run.json")))["cases"]
want = sorted(set(t for c in run for t in expected(c["diagnostics"])))
got = sorted(set(matches(os.path.join(tmp, "run.txt"))))
assert want, "the run had no located diagnostics"
assert got == want, "run:\n got  %s\n want %s" % (got, want)
print("ok: run: %d diagnostics matched exactly" % len(got))
PY
echo "ok: problem matcher"
