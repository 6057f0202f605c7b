# Ctrl-C (SIGINT) or SIGTERM in the middle of a batch: the cases that finished are
# in --json and --junit, the others are `interrupted`, the summary says so, the
# exit status is 130 (as ninja's), and no worker outlives the engine.
source "$(dirname "$0")/lib.sh"
mkdir -p "$TMP/cases"
for f in basic-lit-faces basic-lit-away; do
  sed -e 's|\.\./\.\./shaders|'"$SOURCE_DIR"'/shaders|g' -e 's|\.\./\.\./golden|'"$SOURCE_DIR"'/golden|' \
      "$SOURCE_DIR/cases/basic_lighting/$f.yaml" >"$TMP/cases/a-$f.yaml"
done
# Long-running cases after them, so the signal arrives while they run.
for i in 1 2 3 4; do
  sed -e 's|\.\./\.\./shaders/specular.frag|'"$E2E"'/shaders/hang.frag|' \
      -e 's|\.\./\.\./shaders|'"$SOURCE_DIR"'/shaders|g' -e 's|\.\./\.\./golden|'"$SOURCE_DIR"'/golden|' \
      -e "s|^name: .*|name: z-hang-$i|" \
      "$SOURCE_DIR/cases/specular/specular-highlight.yaml" >"$TMP/cases/z-hang-$i.yaml"
done

for sig in INT TERM; do
  rm -f "$TMP/r.json" "$TMP/r.xml"
  "$SHADERCHECK" run "$TMP/cases" --jobs 1 --timeout 60 --no-lint --json "$TMP/r.json" --junit "$TMP/r.xml" \
    >"$TMP/out" 2>&1 &
  pid=$!
  # Wait until both quick cases have finished, then interrupt.
  for _ in $(seq 1 200); do
    [ "$(grep -c '^PASS: ' "$TMP/out" || true)" -ge 2 ] && break
    sleep 0.05
  done
  sleep 0.3
  kill -s "$sig" "$pid"
  status=0
  wait "$pid" || status=$?
  [ "$status" -eq 130 ] || { cat "$TMP/out" >&2; fail "SIG$sig: exit status $status, want 130"; }
  [ -f "$TMP/r.json" ] || fail "SIG$sig: no JSON report"
  [ -f "$TMP/r.xml" ] || fail "SIG$sig: no JUnit report"
  python3 - "$TMP/r.json" "$TMP/r.xml" <<'PY' || fail "SIG$sig: reports do not hold what finished"
import json, sys, xml.dom.minidom
r = json.load(open(sys.argv[1]))
v = {c["name"]: c["verdict"] for c in r["cases"]}
assert len(v) == 6, v
assert v["a-basic-lit-faces"] == "pass" and v["a-basic-lit-away"] == "pass", v
assert all(v[f"z-hang-{i}"] == "interrupted" for i in range(1, 5)), v
assert r["summary"]["interrupted"] is True, r["summary"]
doc = xml.dom.minidom.parse(sys.argv[2])
assert len(doc.getElementsByTagName("skipped")) == 4
PY
  grep -q "interrupted" "$TMP/out" || fail "SIG$sig: the summary does not say it was interrupted"
  sleep 0.2
  for f in /proc/[0-9]*/cmdline; do
    if tr '\0' ' ' <"$f" 2>/dev/null | grep -q "run $TMP/cases"; then fail "SIG$sig: a process was left behind: $f"; fi
  done
done
echo "ok: SIGINT and SIGTERM mid-batch give 130 and complete reports"
