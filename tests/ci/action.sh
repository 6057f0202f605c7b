# action.yml and the example workflow (docs/examples/shadercheck-workflow.yml) pass
# actionlint, which also checks the workflow's use of the local action's inputs.
# actionlint: `go install github.com/rhysd/actionlint/cmd/actionlint@v1.7.12` (the
# Go module proxy); this test installs it into the build tree when Go is there and
# it is missing, and skips (77) when neither is.
source "$(dirname "$0")/../e2e/lib.sh"
: "${BUILD_DIR:?set by ctest}"
al=$(command -v actionlint || true)
[ -z "$al" ] && [ -x "$BUILD_DIR/tools/actionlint" ] && al=$BUILD_DIR/tools/actionlint
if [ -z "$al" ] && command -v go >/dev/null; then
  GOBIN="$BUILD_DIR/tools" GOFLAGS=-mod=mod go install github.com/rhysd/actionlint/cmd/actionlint@v1.7.12 \
    >"$TMP/go.log" 2>&1 && al=$BUILD_DIR/tools/actionlint || cat "$TMP/go.log"
fi
[ -n "$al" ] || { echo "SKIP: actionlint not found and could not be installed (go install github.com/rhysd/actionlint/cmd/actionlint@v1.7.12)"; exit 77; }
"$al" -version | head -1
# The action's metadata, as a composite action must be.
PY=python3
/usr/bin/python3 -c "import yaml" 2>/dev/null && PY=/usr/bin/python3  # Debian's python3-yaml
"$PY" - "$SOURCE_DIR/action.yml" <<'PY'
import sys
try:
    import yaml
except ImportError:
    yaml = None
text = open(sys.argv[1]).read()
if yaml:
    a = yaml.safe_load(text)
    assert a["runs"]["using"] == "composite", a["runs"]
    for step in a["runs"]["steps"]:
        assert "uses" in step or "shell" in step, "a run step without shell: %s" % step.get("name")
    for k in ("shaders", "cases", "deb", "upload-sarif", "report-name"):
        assert k in a["inputs"], k
    names = [s.get("uses", "") for s in a["runs"]["steps"]]
    assert any(n.startswith("github/codeql-action/upload-sarif@") for n in names), names
    assert any(n.startswith("actions/upload-artifact@") for n in names), names
print("ok: action.yml is a composite action" + ("" if yaml else " (not parsed: no PyYAML)"))
PY
# A repository that uses the action from its own root (uses: ./), with the example workflow.
mkdir -p "$TMP/repo/.github/workflows"
cp "$SOURCE_DIR/action.yml" "$TMP/repo/action.yml"
sed 's#uses: shadercheck/shadercheck@v0.2.0#uses: ./#' "$SOURCE_DIR/docs/examples/shadercheck-workflow.yml" \
  >"$TMP/repo/.github/workflows/shaders.yml"
cp "$SOURCE_DIR/docs/examples/shadercheck-workflow.yml" "$TMP/repo/.github/workflows/published.yml"
git -C "$TMP/repo" init -q
(cd "$TMP/repo" && "$al" .github/workflows/shaders.yml .github/workflows/published.yml) || fail "actionlint"
# actionlint does check a local action's inputs: a misspelt one is an error.
sed -i 's/shaders: shaders/shaderz: shaders/' "$TMP/repo/.github/workflows/shaders.yml"
if (cd "$TMP/repo" && "$al" .github/workflows/shaders.yml) >"$TMP/al.txt" 2>&1; then
  fail "actionlint accepted an input the action does not have"
fi
grep -q "shaderz" "$TMP/al.txt" || { cat "$TMP/al.txt"; fail "actionlint's complaint does not name the input"; }
echo "ok: action.yml and the example workflow pass actionlint"
