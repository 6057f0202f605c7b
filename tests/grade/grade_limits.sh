# Archives through libzip and the submission limits, each failure with its real
# reason (security tracker): a zip64 archive opens; a member with a bad CRC is an
# error the student sees; a zip cut at 2000 members and shaders 8 folders deep say
# so instead of "the submission is empty" or "no file matches"; a --memory-limit
# too low for the lab's own shaders stops the run before anyone is graded.
source "$SOURCE_DIR/tests/e2e/lib.sh"
S="$SOURCE_DIR/shaders"
mkdir -p "$TMP/class" "$TMP/deep"
sed "s|\.\./cases/|$SOURCE_DIR/cases/|" "$SOURCE_DIR/assignments/lab09.yaml" >"$TMP/lab09.yaml"
python3 - "$S" "$TMP/class" <<'PY'
import os, sys, zipfile
src, out = sys.argv[1], sys.argv[2]
files = [f"{e}.{x}" for e in ("lighting_scene", "basic_lighting", "specular", "materials") for x in ("vert", "frag")]
def data(f): return open(os.path.join(src, f), "rb").read()
# zip64: every record in its 64-bit form.
with zipfile.ZipFile(os.path.join(out, "zip64.zip"), "w", zipfile.ZIP_DEFLATED, allowZip64=True) as z:
    for f in files:
        with z.open(f, "w", force_zip64=True) as w: w.write(data(f))
# A stored member whose bytes were changed after zipping: its CRC no longer matches.
with zipfile.ZipFile(os.path.join(out, "badcrc.zip"), "w", zipfile.ZIP_STORED) as z:
    for f in files: z.writestr(f, data(f))
raw = bytearray(open(os.path.join(out, "badcrc.zip"), "rb").read())
at = raw.find(b"Example 22") # inside specular.frag's stored bytes
raw[at] ^= 0x20
open(os.path.join(out, "badcrc.zip"), "wb").write(bytes(raw))
# 2100 members, the shaders after the first 2000.
with zipfile.ZipFile(os.path.join(out, "many.zip"), "w", zipfile.ZIP_DEFLATED) as z:
    for i in range(2100): z.writestr(f"junk/{i:04d}.txt", "x")
    for f in files: z.writestr(f, data(f))
PY
d="$TMP/class/deep/1/2/3/4/5/6/7/8"; mkdir -p "$d"
cp "$S"/{lighting_scene,basic_lighting,specular,materials}.{vert,frag} "$d/"

expect_status 0 "$SHADERCHECK" grade "$TMP/lab09.yaml" --submissions "$TMP/class" --out "$TMP/g" --jobs 2 --no-explain
python3 - "$TMP/g" <<'PY' || fail "archive and limit messages"
import csv, json, os, sys
g = sys.argv[1]
rows = {r["student"]: r for r in csv.DictReader(open(os.path.join(g, "gradebook.csv"), newline=""))}
assert float(rows["zip64"]["total"]) == 16, rows["zip64"]
res = {s["name"]: s for s in json.load(open(os.path.join(g, "results.json")))["students"]}
def problems(s): return [d["text"] for e in res[s]["exercises"] for d in e["problems"]] + [d["text"] for d in res[s]["problems"]]
crc = problems("badcrc")
assert any("specular.frag" in t and "CRC" in t for t in crc), crc
assert float(rows["badcrc"]["specular"]) == 0 and float(rows["badcrc"]["lighting_scene"]) == 2, rows["badcrc"]
many = problems("many")
assert any("more than 2000 files" in t for t in many), many
assert not any("is empty" in t for t in many), many
deep = problems("deep")
assert any("levels deep are not looked into" in t and "deep" in t for t in deep), deep
assert not any("is empty" in t for t in deep), deep
PY
for s in badcrc many deep; do grep -q "CRC\|more than 2000 files\|levels deep" "$TMP/g/students/$s/report.md" ||
  fail "$s's report does not say why"; done

# A memory limit the lab's own shaders cannot render under: the run stops, saying so.
mkdir -p "$TMP/one" && cp -r "$TMP/class/zip64.zip" "$TMP/one/"
expect_status 2 "$SHADERCHECK" grade "$TMP/lab09.yaml" --submissions "$TMP/one" --out "$TMP/g2" --jobs 1 \
  --memory-limit 64 --no-explain
expect_output "do not render under the grader's limits"
expect_output "raise --memory-limit"
grep -q "crash" "$TMP/g2/gradebook.csv" 2>/dev/null && fail "students were graded under a broken limit"
# Near the edge (600-1000 MiB on Debian 12 and 13) a limit either stops the run or costs the lab's
# own shaders nothing: the check renders every case as the workers will, and a case that runs out
# in a worker that has grown is run again in a fresh one.
for m in 600 700 800 900 1000; do
  rm -rf "$TMP/g3"
  "$SHADERCHECK" grade "$TMP/lab09.yaml" --submissions "$TMP/one" --out "$TMP/g3" --jobs 1 --memory-limit $m \
    --no-explain >"$TMP/edge" 2>&1 && rc=0 || rc=$?
  if [ $rc = 2 ]; then grep -q "do not render under the grader's limits" "$TMP/edge" || { cat "$TMP/edge"; fail "$m MiB: exit 2 without the limits message"; }
  elif [ $rc = 0 ]; then
    total=$(python3 -c 'import csv,sys; print(next(csv.DictReader(open(sys.argv[1])))["total"])' "$TMP/g3/gradebook.csv")
    [ "$total" = 16 ] || [ "$total" = 16.0 ] || { cat "$TMP/edge"; fail "$m MiB: the lab's own shaders got $total of 16"; }
  else cat "$TMP/edge"; fail "$m MiB: exit $rc"; fi
done
echo "ok: zip64, bad CRC, 2000 members, 8 folders deep, memory limit and its edge"
