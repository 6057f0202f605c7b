# A grading run killed with SIGKILL in the middle of the batch, then run again,
# resumes from its journal: nothing finished is graded twice, nothing is lost,
# and every output is what an uninterrupted run writes.
source "$SOURCE_DIR/tests/e2e/lib.sh"
python3 "$SOURCE_DIR/tests/grade/make_class.py" "$SOURCE_DIR" "$TMP/lab"
rm -rf "$TMP/lab/class/05-runs-forever"   # its time limit only makes this test slower
A="$TMP/lab/lab09-test.yaml"
expect_status 0 "$SHADERCHECK" grade "$A" --submissions "$TMP/lab/class" --out "$TMP/whole" --jobs 2
total=$(wc -l <"$TMP/whole/journal.jsonl")

"$SHADERCHECK" grade "$A" --submissions "$TMP/lab/class" --out "$TMP/cut" --jobs 1 >"$TMP/cut.log" 2>&1 &
pid=$!
for _ in $(seq 1 400); do
  [ -f "$TMP/cut/journal.jsonl" ] && [ "$(wc -l <"$TMP/cut/journal.jsonl")" -ge 40 ] && break
  sleep 0.025
done
kill -KILL "$pid"
wait "$pid" 2>/dev/null || true
sleep 0.3
# Read /proc directly: procps (pgrep) is not on a minimal Debian.
for f in /proc/[0-9]*/cmdline; do
  if tr '\0' ' ' <"$f" 2>/dev/null | grep -qF "grade $A"; then fail "a worker outlived the killed run: $f"; fi
done
done_before=$(grep -c $'}\n' <(cat "$TMP/cut/journal.jsonl"; echo) || true)
done_before=$(python3 -c 'import json,sys
n=0
for l in open(sys.argv[1], "rb").read().split(b"\n"):
    try: json.loads(l); n+=1
    except Exception: pass
print(n)' "$TMP/cut/journal.jsonl")
[ "$done_before" -ge 40 ] && [ "$done_before" -lt "$total" ] || fail "killed at $done_before of $total jobs: not mid-batch"
[ -e "$TMP/cut/gradebook.csv" ] && fail "a killed run left a gradebook"

expect_status 0 "$SHADERCHECK" grade "$A" --submissions "$TMP/lab/class" --out "$TMP/cut" --jobs 2
expect_output "resuming: $done_before of $total jobs already graded"
expect_output "$total jobs ($((total - done_before)) run, $done_before from the journal)"
python3 - "$TMP/cut/journal.jsonl" "$total" <<'PY' || fail "journal has lost or duplicated jobs"
import json, sys
keys = [json.loads(l)["key"] for l in open(sys.argv[1])]
assert len(keys) == len(set(keys)) == int(sys.argv[2]), (len(keys), len(set(keys)), sys.argv[2])
PY
cmp "$TMP/whole/gradebook.csv" "$TMP/cut/gradebook.csv" || fail "gradebook differs from an uninterrupted run"
cmp "$TMP/whole/summary.md" "$TMP/cut/summary.md" || fail "summary differs from an uninterrupted run"
for s in "$TMP/whole/students/"*; do
  cmp "$s/report.md" "$TMP/cut/students/$(basename "$s")/report.md" || fail "report of $(basename "$s") differs"
done
python3 - "$TMP/whole/results.json" "$TMP/cut/results.json" <<'PY' || fail "results.json differs"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
for j in (a, b):
    j.pop("run")
    for s in j["students"]:
        for e in s["exercises"]:
            for c in e["cases"]: c.pop("time_ms")
assert a == b
PY
# A third run grades nothing again.
expect_status 0 "$SHADERCHECK" grade "$A" --submissions "$TMP/lab/class" --out "$TMP/cut" --jobs 2
expect_output "(0 run, $total from the journal)"
echo "ok: killed after $done_before of $total jobs, resumed without loss or duplicates"
