# sweep at one small size on every 20th mutant: the CSV has a row per comparator with
# sane counts (the full sweep is scripts/sweep.sh; its figures are in docs/).
source "$SOURCE_DIR/tests/e2e/lib.sh"
cd "$SOURCE_DIR"
expect_status 0 "$SHADERCHECK" sweep --sizes 32 --mutant-stride 20 -j2 --csv "$TMP/s.csv" -q
python3 - "$TMP/s.csv" <<'PY' || fail "sweep CSV"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [r["comparator"] for r in rows] == ["exact", "threshold", "position", "rmse"], rows
for r in rows:
    assert r["size"] == "32" and int(r["jobs"]) > 0 and float(r["time_ms_median"]) > 0, r
    assert int(r["mutants_caught"]) <= int(r["mutants_observable"]) > 0, r
    assert int(r["correct_total"]) >= 10 and int(r["wrong_total"]) >= 15, r
exact = rows[0]
assert exact["mutants_caught"] == exact["mutants_observable"], "exact catches every observable mutant"
PY
expect_status 2 "$SHADERCHECK" sweep --comparators nope
echo "ok: sweep"
