#!/usr/bin/env bash
# Benchmark of `shadercheck grade` (docs/BENCHMARKS.md, "## Grade"): N synthetic
# submissions (tests/grade/make_class.py --bench) against assignments/lab09.yaml,
# RUNS times each with Mesa's shader cache cold (a new empty MESA_SHADER_CACHE_DIR
# per run) and warm (a cache filled by one untimed run), on JOBS workers.
#
# The floor is what no grader can avoid: compiling and JIT-compiling each
# submission's programs once. It is measured in the same runs, from the phases
# the workers record per job: for each (student, exercise), the build time plus
# the first draw's excess over a steady draw (llvmpipe JITs at the first draw).
#
#   scripts/bench_grade.sh [N=100] [RUNS=3] [JOBS=2]    (SHADERCHECK= picks the binary)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
N=${1:-100}
RUNS=${2:-3}
JOBS=${3:-2}
BIN=${SHADERCHECK:-$ROOT/build-grade/shadercheck-engine}
[ -x "$BIN" ] || BIN=$ROOT/build/shadercheck-engine
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
python3 "$ROOT/tests/grade/make_class.py" "$ROOT" "$TMP/lab" --bench "$N"
A="$ROOT/assignments/lab09.yaml"
load_before=$(cut -d' ' -f1-3 /proc/loadavg)

run() {  # run LABEL CACHE_DIR EXTRA...: one timed run, appends a JSON line to $TMP/runs
  local label=$1 cache=$2; shift 2
  rm -rf "$TMP/out"
  local t0 t1
  t0=$(date +%s.%N)
  MESA_SHADER_CACHE_DIR=$cache "$BIN" grade "$A" --submissions "$TMP/lab/class" --out "$TMP/out" \
    --jobs "$JOBS" -q "$@" >/dev/null
  t1=$(date +%s.%N)
  python3 - "$TMP/out/journal.jsonl" "$label" "$t0" "$t1" "$N" "$JOBS" >>"$TMP/runs" <<'PY'
import json, statistics, sys
path, label, t0, t1, n, jobs = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), int(sys.argv[5]), int(sys.argv[6])
by_prog = {}
for line in open(path):
    j = json.loads(line)
    if "/lint:" in j["key"]:
        continue
    student = j["key"].split("/")[0]
    case = j["result"]["name"]
    ph = j["result"].get("phases_ms", {})
    by_prog.setdefault((student, case.split("-")[0]), []).append(ph)
steady = [p.get("draw", 0) for jobs_ in by_prog.values() for p in jobs_ if p.get("build", 0) == 0 and "draw" in p]
steady_draw = statistics.median(steady) if steady else 0.0
floor = 0.0
for jobs_ in by_prog.values():
    first = max(jobs_, key=lambda p: p.get("build", 0) + p.get("draw", 0))
    floor += first.get("build", 0) + max(0.0, first.get("draw", 0) - steady_draw)
print(json.dumps({"label": label, "wall_s": t1 - t0, "floor_cpu_s": floor / 1000, "n": n, "jobs": jobs}))
PY
}

for r in $(seq 1 "$RUNS"); do
  run cold "$TMP/cache-cold-$r"
done
run prime "$TMP/cache-warm"
for r in $(seq 1 "$RUNS"); do
  run warm "$TMP/cache-warm"
done
for r in $(seq 1 "$RUNS"); do
  run warm-nolint "$TMP/cache-warm" --no-lint
done

load_after=$(cut -d' ' -f1-3 /proc/loadavg)
echo "load average before: $load_before, after: $load_after"
renderer=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["run"]["renderer"])' "$TMP/out/results.json")
python3 - "$TMP/runs" "$renderer" "$BIN" <<'PY'
import json, platform, statistics, subprocess, sys
runs = [json.loads(l) for l in open(sys.argv[1])]
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), platform.machine())
print(f"machine: {cpu}, {subprocess.check_output(['nproc']).decode().strip()} cores; renderer: {sys.argv[2]}")
print(f"binary: {sys.argv[3]}")
print("| shader cache | runs | wall (median) | per submission | floor per submission (compile+JIT / workers) | wall / floor |")
print("|---|---|---|---|---|---|")
for label in ("cold", "warm", "warm-nolint"):
    rs = [r for r in runs if r["label"] == label]
    if not rs:
        continue
    n, jobs = rs[0]["n"], rs[0]["jobs"]
    wall = statistics.median(r["wall_s"] for r in rs)
    floor = statistics.median(r["floor_cpu_s"] for r in rs) / jobs
    print(f"| {label} | {len(rs)} | {wall:.2f} s | {wall / n * 1000:.0f} ms | {floor / n * 1000:.0f} ms | {wall / floor:.2f}x |")
print("(each run: " + ", ".join(f"{r['label']} {r['wall_s']:.2f}s" for r in runs) + ")")
PY
