# `run --shard K/N` on the shipped cases, then `merge`: the merged JSON and JUnit
# equal the unsharded run's field by field (times aside); every case is in exactly
# one shard, the same one on a rerun and under Bazel's or Slurm's variables; merge
# refuses a missing, doubled or foreign shard.
source "$SOURCE_DIR/tests/e2e/lib.sh"
CMP="python3 $SOURCE_DIR/tests/scale/compare_reports.py"
cases="$SOURCE_DIR/cases"
expect_status 0 "$SHADERCHECK" run -q "$cases" --json "$TMP/all.json" --junit "$TMP/all.xml"

for k in 1 2 3; do
  expect_status 0 "$SHADERCHECK" run -q "$cases" --shard "$k/3" --json "$TMP/s$k.json"
  expect_output "shard $k/3:"
done
python3 - "$TMP" <<'PY' || fail "shards do not partition the cases"
import json, sys
d = sys.argv[1]
names = [c["file"] for k in (1, 2, 3) for c in json.load(open(f"{d}/s{k}.json"))["cases"]]
allc = [c["file"] for c in json.load(open(f"{d}/all.json"))["cases"]]
assert sorted(names) == sorted(allc) and len(set(names)) == len(names), (names, allc)
assert all(json.load(open(f"{d}/s{k}.json"))["shard"]["count"] == 3 for k in (1, 2, 3))
PY
# Stable: a rerun puts the same cases in the same shard.
expect_status 0 "$SHADERCHECK" run -q "$cases" --shard 2/3 --json "$TMP/s2-again.json"
[ "$(verdicts "$TMP/s2.json")" = "$(verdicts "$TMP/s2-again.json")" ] || fail "shard 2/3 changed on a rerun"

# Given in any order, the shards merge into the unsharded run.
expect_status 0 "$SHADERCHECK" merge --json "$TMP/merged.json" --junit "$TMP/merged.xml" "$TMP/s3.json" "$TMP/s1.json" "$TMP/s2.json"
expect_output "merged 3 shards"
$CMP json "$TMP/all.json" "$TMP/merged.json" || fail "merged JSON differs from the unsharded run"
$CMP junit "$TMP/all.xml" "$TMP/merged.xml" || fail "merged JUnit differs from the unsharded run"
grep -q '"shard"' "$TMP/merged.json" && fail "the merged report still says it is a shard"

# A missing, doubled or foreign shard is an error, not a smaller report.
expect_status 2 "$SHADERCHECK" merge --json "$TMP/m.json" "$TMP/s1.json" "$TMP/s2.json"
expect_output "shard 3/3 missing"
expect_status 2 "$SHADERCHECK" merge --json "$TMP/m.json" "$TMP/s1.json" "$TMP/s1.json" "$TMP/s2.json"
expect_output "is also"
expect_status 0 "$SHADERCHECK" run -q "$cases" --shard 1/2 --json "$TMP/h1.json"
expect_status 2 "$SHADERCHECK" merge --json "$TMP/m.json" "$TMP/h1.json" "$TMP/s2.json" "$TMP/s3.json"
expect_output "another run"
expect_status 2 "$SHADERCHECK" merge --json "$TMP/m.json" "$TMP/all.json" "$TMP/s1.json"
expect_output "not the report of a sharded run"

# Bazel: TEST_TOTAL_SHARDS / TEST_SHARD_INDEX (0-based), and the status file is touched.
expect_status 0 env TEST_TOTAL_SHARDS=3 TEST_SHARD_INDEX=1 TEST_SHARD_STATUS_FILE="$TMP/bazel-status" \
  "$SHADERCHECK" run -q "$cases" --json "$TMP/bazel.json"
[ -f "$TMP/bazel-status" ] || fail "TEST_SHARD_STATUS_FILE was not touched"
expect_output "shard 2/3 (from TEST_SHARD_INDEX"
[ "$(verdicts "$TMP/bazel.json")" = "$(verdicts "$TMP/s2.json")" ] || fail "Bazel's shard 1 is not --shard 2/3"
# Slurm: --array=10-14:2 gives tasks 10, 12, 14; task 12 is the second of three.
expect_status 0 env SLURM_ARRAY_TASK_ID=12 SLURM_ARRAY_TASK_MIN=10 SLURM_ARRAY_TASK_MAX=14 SLURM_ARRAY_TASK_STEP=2 \
  SLURM_ARRAY_TASK_COUNT=3 "$SHADERCHECK" run -q "$cases" --json "$TMP/slurm.json"
[ "$(verdicts "$TMP/slurm.json")" = "$(verdicts "$TMP/s2.json")" ] || fail "Slurm's task 12 of 10-14:2 is not --shard 2/3"
# --shard 1/1 overrides the environment; a task id off the array's steps is an error.
expect_status 0 env SLURM_ARRAY_TASK_ID=12 SLURM_ARRAY_TASK_MIN=10 SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_STEP=2 \
  "$SHADERCHECK" run -q "$cases" --shard 1/1 --json "$TMP/one.json"
[ "$(verdicts "$TMP/one.json")" = "$(verdicts "$TMP/all.json")" ] || fail "--shard 1/1 did not run every case"
expect_status 2 env SLURM_ARRAY_TASK_ID=11 SLURM_ARRAY_TASK_MIN=10 SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_STEP=2 \
  "$SHADERCHECK" run -q "$cases"
expect_output "not one of 3 evenly spaced tasks"
expect_status 2 "$SHADERCHECK" run -q "$cases" --shard 4/3
expect_status 2 "$SHADERCHECK" run -q "$cases" --shard two
# More shards than cases: the empty ones succeed with nothing to do, and still merge.
for k in $(seq 1 20); do
  "$SHADERCHECK" run -q "$cases" --shard "$k/20" --json "$TMP/t$k.json" >"$TMP/out" 2>&1 || { cat "$TMP/out"; fail "shard $k/20"; }
done
expect_status 0 "$SHADERCHECK" merge --json "$TMP/m20.json" "$TMP"/t*.json
$CMP json "$TMP/all.json" "$TMP/m20.json" || fail "20 shards merged differ from the unsharded run"
echo ok
