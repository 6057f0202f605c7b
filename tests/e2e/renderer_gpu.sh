# `--renderer egl:device N` on a GPU (an EGL device that is not Mesa's software
# device): the shipped cases render there and come back as EGL renders with a
# hardware fingerprint; how many pass against the llvmpipe goldens is printed,
# not required (a GPU rounds differently; docs/stability.md). Skipped (77) on a
# machine without such a device, which is every machine without a GPU.
source "$(dirname "$0")/lib.sh"
: "${RENDER_PROBE:?set by ctest}"
"$RENDER_PROBE" >"$TMP/probe" || true
gpu=$(sed -n 's/^device \([0-9]*\) gpu:.*/\1/p' "$TMP/probe" | head -1)
if [ -z "$gpu" ]; then
  cat "$TMP/probe"
  echo "SKIP: no GPU EGL device here (render_probe lists only software devices or none)"
  exit 77
fi
grep "^device $gpu " "$TMP/probe"
rc=0
"$SHADERCHECK" run "$SOURCE_DIR/cases" --renderer "egl:device $gpu" -j 1 --json "$TMP/gpu.json" >"$TMP/out" 2>&1 || rc=$?
[ "$rc" -le 1 ] || { cat "$TMP/out" >&2; fail "run on egl:device $gpu exited $rc"; }
python3 - "$TMP/gpu.json" "$gpu" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["renderer_spec"] == "egl:device " + sys.argv[2], r["renderer_spec"]
cases = r["cases"]
bad = [(c["name"], c["verdict"], c["message"]) for c in cases if c["verdict"] not in ("pass", "fail")]
assert not bad, bad
for c in cases:
    assert c["backend"] == "egl", c
    assert "llvmpipe" not in c["renderer"] and "softpipe" not in c["renderer"], c["renderer"]
passed = sum(c["verdict"] == "pass" for c in cases)
print("GPU %s: %d of %d shipped cases pass against the llvmpipe goldens" % (cases[0]["renderer"], passed, len(cases)))
for c in cases:
    if c["verdict"] != "pass":
        print("  %s: %s" % (c["name"], c["message"]))
PY
echo "ok: egl:device $gpu renders the shipped cases"
