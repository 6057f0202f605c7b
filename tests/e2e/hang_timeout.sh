# A shader that really runs long (60000 dependent iterations per fragment) becomes
# `timeout` within the limit plus a second; the other cases of the batch still run
# and pass; no worker process is left behind.
source "$(dirname "$0")/lib.sh"
mkdir -p "$TMP/cases"
sed -e 's|\.\./\.\./shaders/specular.frag|'"$E2E"'/shaders/hang.frag|' \
    -e 's|\.\./\.\./shaders|'"$SOURCE_DIR"'/shaders|g' -e 's|\.\./\.\./golden|'"$SOURCE_DIR"'/golden|' \
    "$SOURCE_DIR/cases/specular/specular-highlight.yaml" >"$TMP/cases/a-hang.yaml"
for f in basic-lit-faces basic-lit-away; do
  sed -e 's|\.\./\.\./shaders|'"$SOURCE_DIR"'/shaders|g' -e 's|\.\./\.\./golden|'"$SOURCE_DIR"'/golden|' \
      "$SOURCE_DIR/cases/basic_lighting/$f.yaml" >"$TMP/cases/b-$f.yaml"
done
start=$(date +%s.%N)
expect_status 1 "$SHADERCHECK" run "$TMP/cases" --jobs 1 --timeout 1 --json "$TMP/r.json"
end=$(date +%s.%N)
[ "$(verdict_of "$TMP/r.json" a-hang)" = timeout ] || fail "hang was not a timeout"
[ "$(verdict_of "$TMP/r.json" b-basic-lit-faces)" = pass ] || fail "the batch did not go on"
[ "$(verdict_of "$TMP/r.json" b-basic-lit-away)" = pass ] || fail "the batch did not go on"
python3 - "$TMP/r.json" <<'PY' || fail "timeout not within limit + 1 s"
import json, sys
c = next(c for c in json.load(open(sys.argv[1]))["cases"] if c["name"] == "a-hang")
assert 1000 <= c["time_ms"] < 2000, c["time_ms"]
PY
elapsed=$(python3 -c "print($end - $start)")
python3 -c "import sys; sys.exit(0 if $elapsed < 6 else 1)" || fail "batch took ${elapsed}s"
sleep 0.2
# No process of this run is left (procps may not be installed: read /proc directly).
for f in /proc/[0-9]*/cmdline; do
  if tr '\0' ' ' <"$f" 2>/dev/null | grep -q "run $TMP/cases"; then fail "a worker was left behind: $f"; fi
done
echo "ok: timeout in limit, batch went on, ${elapsed}s"
