# No verdict or metric depends on which cases ran before it in the same worker:
# the suite run in different orders and with different job counts gives the same
# results. A case that binds an extra value first must not leak it into the next.
source "$(dirname "$0")/lib.sh"
mapfile -t files < <(find "$SOURCE_DIR/cases" -name '*.yaml' | sort)
mapfile -t reversed < <(printf '%s\n' "${files[@]}" | sort -r)
mapfile -t shuffled < <(printf '%s\n' "${files[@]}" | awk 'NR%3==0' ; printf '%s\n' "${files[@]}" | awk 'NR%3!=0')
summary() {  # name verdict failing_pixels max_error, sorted
  python3 -c 'import json,sys
for c in json.load(open(sys.argv[1]))["cases"]:
    m = c["metrics"] or {}
    print(c["name"], c["verdict"], m.get("failing_pixels"), (m.get("max_error") or {}).get("value"))' "$1" | sort
}
expect_status 0 "$SHADERCHECK" run "${files[@]}" --jobs 1 --json "$TMP/a.json"
expect_status 0 "$SHADERCHECK" run "${reversed[@]}" --jobs 1 --json "$TMP/b.json"
expect_status 0 "$SHADERCHECK" run "${shuffled[@]}" --jobs 2 --json "$TMP/c.json"
expect_status 0 "$SHADERCHECK" run "${files[@]}" --jobs 3 --json "$TMP/d.json"
summary "$TMP/a.json" >"$TMP/a.txt"
for x in b c d; do
  summary "$TMP/$x.json" >"$TMP/$x.txt"
  diff "$TMP/a.txt" "$TMP/$x.txt" || fail "results differ between orders/job counts ($x)"
done
# Leak check: a case that binds a uniform the next one leaves out. Same program, one
# worker; the second case must render as if nothing had been bound before it.
cp "$SOURCE_DIR/cases/basic_lighting/basic-lit-away.yaml" "$TMP/1-first.yaml"
sed -e 's|^golden: .*|golden: '"$SOURCE_DIR"'/golden/basic-lit-away.png|' \
    -e 's|\.\./\.\./shaders|'"$SOURCE_DIR"'/shaders|g' -i "$TMP/1-first.yaml"
sed -e 's|  lightColor: \[1.0, 1.0, 1.0\]|  lightColor: [0.2, 0.9, 0.1]|' "$TMP/1-first.yaml" >"$TMP/0-leaky.yaml"
sed -e '/^  objectColor:/d' "$TMP/1-first.yaml" >"$TMP/2-unbound.yaml"
"$SHADERCHECK" run "$TMP/0-leaky.yaml" "$TMP/2-unbound.yaml" --jobs 1 --json "$TMP/leak1.json" >/dev/null || true
"$SHADERCHECK" run "$TMP/2-unbound.yaml" --jobs 1 --json "$TMP/leak2.json" >/dev/null || true
python3 - "$TMP/leak1.json" "$TMP/leak2.json" <<'PY' || fail "a value leaked from one case into the next"
import json, sys
a = {c["name"]: c for c in json.load(open(sys.argv[1]))["cases"]}["2-unbound"]
b = json.load(open(sys.argv[2]))["cases"][0]
assert a["verdict"] == b["verdict"] and a["metrics"] == b["metrics"], (a, b)
assert any(d["rule"] == "unbound-uniform" and "objectColor" in d["message"] for d in a["diagnostics"]), a
PY
echo "ok: same results in 4 orders/job counts, no leak"
