# A real Slurm cluster on this machine: munged, slurmctld and slurmd (Debian's
# munge and slurm-wlm), started here on free localhost ports with a configuration
# of our own, and stopped on exit. `sbatch --array=0-3` grades a synthetic class
# of 100 submissions in four array tasks (shadercheck reads SLURM_ARRAY_TASK_*),
# `merge --grades` combines them, and the gradebook equals the one-machine run's.
# Exit 77 (skipped, with the reason) where a cluster cannot run: not root, or the
# daemons are not installed.
source "$SOURCE_DIR/tests/e2e/lib.sh"
skip() { echo "SKIPPED: $*"; exit 77; }
[ "$(id -u)" = 0 ] || skip "slurmd must run as root to start jobs (this test starts its own cluster)"
for tool in munged slurmctld slurmd sbatch sinfo squeue scancel; do
  command -v "$tool" >/dev/null || [ -x "/usr/sbin/$tool" ] ||
    skip "$tool not found: apt-get install --no-install-recommends munge slurm-wlm (scripts/deps.txt)"
done
export PATH="$PATH:/usr/sbin"
STUDENTS=${STUDENTS:-100}
C="$TMP/cluster"
mkdir -p "$C/state" "$C/spool" "$C/shards"
chmod 755 "$TMP" "$C"
pids=()
cleanup() {
  [ -n "${SLURM_CONF:-}" ] && scancel --quiet --user=root >/dev/null 2>&1 || true
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  rm -rf "$TMP"
}
trap cleanup EXIT

# Free ports for slurmctld and slurmd.
read -r CTLD_PORT SLURMD_PORT < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')

dd if=/dev/urandom of="$C/munge.key" bs=1024 count=1 status=none
chmod 400 "$C/munge.key"
munged --force --key-file="$C/munge.key" --socket="$C/munge.sock" --pid-file="$C/munged.pid" \
  --log-file="$C/munged.log" --seed-file="$C/munge.seed" --foreground >"$C/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do [ -S "$C/munge.sock" ] && break; sleep 0.1; done
[ -S "$C/munge.sock" ] || { cat "$C/munged.out" >&2; fail "munged did not start"; }

cpus=$(nproc)
cat >"$C/slurm.conf" <<CONF
ClusterName=shadercheck-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$C/munge.sock
CredType=cred/munge
StateSaveLocation=$C/state
SlurmdSpoolDir=$C/spool
SlurmctldPidFile=$C/slurmctld.pid
SlurmdPidFile=$C/slurmd.pid
SlurmctldLogFile=$C/slurmctld.log
SlurmdLogFile=$C/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MailProg=/bin/true
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$C/slurm.conf"
slurmctld -D -c -f "$SLURM_CONF" >"$C/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N localhost -f "$SLURM_CONF" >"$C/slurmd.out" 2>&1 &
pids+=($!)
up=""
for _ in $(seq 150); do
  state=$(sinfo -h -n localhost -o %T 2>/dev/null || true)
  case "$state" in idle*|mixed*|allocated*) up=1; break ;; esac
  sleep 0.2
done
[ -n "$up" ] || { cat "$C"/slurmctld.log "$C"/slurmd.log "$C"/*.out >&2 2>/dev/null; fail "the Slurm node did not come up (state '$state')"; }
echo "slurm: node localhost up with $cpus CPUs (slurmctld :$CTLD_PORT, slurmd :$SLURMD_PORT)"

python3 "$SOURCE_DIR/tests/grade/make_class.py" "$SOURCE_DIR" "$TMP/lab" --bench "$STUDENTS"
A="$SOURCE_DIR/assignments/lab09.yaml"
# Each array task grades its shard (shard = task index + 1 of 4, from SLURM_ARRAY_TASK_*).
t0=$(date +%s.%N)
# sbatch --wait polls with a back-off of up to 32 s; squeue every 0.2 s says sooner
# when the array is done. Each task ends its log with GRADE-OK when grade succeeded.
jid=$(sbatch --parsable --array=0-3 --cpus-per-task=1 --output="$C/task-%a.log" --job-name=grade \
  --wrap "date +%s.%N; \"$SHADERCHECK\" grade \"$A\" --submissions \"$TMP/lab/class\" --out \"$C/shards/\$SLURM_ARRAY_TASK_ID\" --jobs 1 -q --no-progress && echo GRADE-OK; date +%s.%N") ||
  fail "sbatch failed: $jid"
for _ in $(seq 4500); do
  [ -z "$(squeue -h -j "${jid%%;*}" 2>/dev/null)" ] && break
  sleep 0.2
done
[ -z "$(squeue -h -j "${jid%%;*}" 2>/dev/null)" ] || fail "the array job did not finish within 15 minutes"
for k in 0 1 2 3; do
  grep -q GRADE-OK "$C/task-$k.log" 2>/dev/null || { cat "$C/task-$k.log" "$C/slurmd.log" >&2 2>/dev/null; fail "array task $k failed"; }
done
t1=$(date +%s.%N)
python3 - "$C" "$t0" <<'PY'  # each task's log starts and ends with the time (date +%s.%N)
import sys
c, t0 = sys.argv[1], float(sys.argv[2])
spans = []
for k in range(4):
    lines = [l for l in open(f"{c}/task-{k}.log").read().split() if l.replace(".", "").isdigit()]
    spans.append((float(lines[0]) - t0, float(lines[-1]) - float(lines[0])))
print("slurm: tasks started after", ", ".join(f"{s:.1f}" for s, _ in spans), "s; ran", ", ".join(f"{d:.1f}" for _, d in spans), "s")
PY
for k in 0 1 2 3; do
  grep -q "shard $((k + 1))/4 (from SLURM_ARRAY_TASK_ID" "$C/task-$k.log" || { cat "$C/task-$k.log" >&2; fail "task $k did not grade shard $((k + 1))/4"; }
done
expect_status 0 "$SHADERCHECK" merge --grades "$TMP/merged" "$C"/shards/0 "$C"/shards/1 "$C"/shards/2 "$C"/shards/3
t2=$(date +%s.%N)
expect_status 0 "$SHADERCHECK" grade "$A" --submissions "$TMP/lab/class" --out "$TMP/one" --jobs "$cpus" -q
t3=$(date +%s.%N)
cmp "$TMP/one/gradebook.csv" "$TMP/merged/gradebook.csv" || fail "the Slurm gradebook differs from the one-machine run"
python3 "$SOURCE_DIR/tests/scale/compare_reports.py" grades "$TMP/one" "$TMP/merged" || fail "Slurm outputs differ"
n=$(($(wc -l <"$TMP/merged/gradebook.csv") - 1))
[ "$n" -eq "$STUDENTS" ] || fail "the merged gradebook has $n students, not $STUDENTS"
python3 -c "import sys; t0,t1,t2,t3=map(float,sys.argv[1:5]); print(f'slurm: {sys.argv[5]} students, 4 array tasks in {t1-t0:.1f} s, merge {t2-t1:.1f} s; one machine {t3-t2:.1f} s')" \
  "$t0" "$t1" "$t2" "$t3" "$STUDENTS"
echo ok
