# `grade --shard K/N` over a synthetic class, then `merge --grades`: gradebook.csv,
# summary.md and every student's reports are byte for byte those of one unsharded
# run, results.json field by field (times aside), and the images are all there.
# A missing shard makes merge fail instead of writing a partial gradebook.
source "$SOURCE_DIR/tests/e2e/lib.sh"
CMP="python3 $SOURCE_DIR/tests/scale/compare_reports.py"
python3 "$SOURCE_DIR/tests/grade/make_class.py" "$SOURCE_DIR" "$TMP/lab" --bench "${STUDENTS:-12}"
A="$SOURCE_DIR/assignments/lab09.yaml"
expect_status 0 "$SHADERCHECK" grade "$A" --submissions "$TMP/lab/class" --out "$TMP/one" --jobs 2 -q
for k in 1 2 3; do
  expect_status 0 "$SHADERCHECK" grade "$A" --submissions "$TMP/lab/class" --out "$TMP/s$k" --jobs 2 -q --shard "$k/3"
  [ -f "$TMP/s$k/shard.json" ] || fail "shard $k/3 wrote no shard.json"
done
python3 - "$TMP" <<'PY' || fail "the shards do not partition the class"
import csv, sys
d = sys.argv[1]
rows = lambda p: [r["student"] for r in csv.DictReader(open(p, newline=""))]
parts = [s for k in (1, 2, 3) for s in rows(f"{d}/s{k}/gradebook.csv")]
assert sorted(parts) == sorted(rows(f"{d}/one/gradebook.csv")) and len(set(parts)) == len(parts), parts
PY
expect_status 0 "$SHADERCHECK" merge --grades "$TMP/merged" "$TMP/s2" "$TMP/s3" "$TMP/s1"
cmp "$TMP/one/gradebook.csv" "$TMP/merged/gradebook.csv" || fail "merged gradebook differs"
$CMP grades "$TMP/one" "$TMP/merged" || fail "merged grade outputs differ from the unsharded run"
# Merging again (into the same folder) gives the same again.
expect_status 0 "$SHADERCHECK" merge --grades "$TMP/merged" "$TMP/s1" "$TMP/s2" "$TMP/s3"
cmp "$TMP/one/gradebook.csv" "$TMP/merged/gradebook.csv" || fail "second merge differs"

expect_status 2 "$SHADERCHECK" merge --grades "$TMP/partial" "$TMP/s1" "$TMP/s3"
expect_output "shard 2/3 missing"
[ -f "$TMP/partial/gradebook.csv" ] && fail "a partial merge wrote a gradebook"
expect_status 2 "$SHADERCHECK" merge --grades "$TMP/bad" "$TMP/one"
expect_output "not the output folder of a sharded"
echo ok
