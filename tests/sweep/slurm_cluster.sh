#!/usr/bin/env bash
# A real single-node Slurm cluster for the sweep tests (docs/sweeps.md): slurmctld and slurmd
# from Debian's slurm-wlm, started here with their own configuration, ports (picked free on
# 127.0.0.1), state, spool and log folders under a temporary folder, and stopped by PID on
# every exit path. Then:
#   1. a 2-experiment x 2-seed x 2-value grid sweep runs locally (--jobs 2);
#   2. the same sweep goes through sbatch as a job array; one task is cancelled mid-run with
#      scancel; --status shows it interrupted; the same command resubmits only that run,
#      which continues from its checkpoint;
#   3. every CSV of every run equals the local sweep's byte for byte (and run.json without
#      its timings); --status --json counts 8 complete, 0 failed;
#   4. a sweep into an --out with a space and a '%' goes through sbatch, its logs there.
# A missing Slurm is a failure, not a skip: .ci/install-deps.sh installs slurm-wlm.
# Usage: slurm_cluster.sh MINDGRAPH SOURCE_DIR
set -euo pipefail
mindgraph=$(realpath "$1")
src=$(realpath "$2")

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
for cmd in slurmctld slurmd sbatch squeue scancel sinfo python3; do
  command -v "$cmd" >/dev/null ||
    fail "$cmd not found: the Slurm test needs Debian's slurm-wlm (.ci/install-deps.sh installs it)"
done
[ "$(id -u)" -eq 0 ] || fail "the Slurm test starts slurmd, which runs jobs as root: run it as root (CI does)"

# Short paths: slurmd keeps Unix sockets in its spool folder (at most 108 characters).
tmp=$(mktemp -d /tmp/mgslurm.XXXXXX)
ctld_pid=""
slurmd_pid=""
cleanup() {
  local status=$?
  set +e
  if [ -n "$ctld_pid" ]; then
    # Jobs first (their processes belong to slurmstepd, not to the daemons), then slurmd,
    # then slurmctld; each by the PID this script started.
    local jobs
    jobs=$(squeue -h -o %A 2>/dev/null | sort -u)  # the private cluster's: ours
    [ -n "$jobs" ] && scancel --full --quiet $jobs 2>/dev/null
    for _ in $(seq 1 50); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
  for pid in $slurmd_pid $ctld_pid; do
    kill "$pid" 2>/dev/null
    for _ in $(seq 1 50); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    kill -9 "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
  done
  if [ "$status" -ne 0 ]; then
    echo "--- slurmctld log" >&2
    tail -n 30 "$tmp/log/slurmctld.log" >&2
    echo "--- slurmd log" >&2
    tail -n 30 "$tmp/log/slurmd.log" >&2
    for f in "$tmp"/slurm-sweep/slurm/logs/*.log; do
      [ -f "$f" ] && { echo "--- $f" >&2; cat "$f" >&2; }
    done
    echo "(kept $tmp)" >&2
  else
    rm -rf "$tmp"
  fi
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}
ctld_port=$(free_port)
slurmd_port=$(free_port)
while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port=$(free_port); done
host=$(hostname -s)
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/log"
cat >"$tmp/slurm.conf" <<CONF
ClusterName=mgtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/none
CredType=cred/none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
NodeName=mgnode NodeAddr=127.0.0.1 NodeHostname=$host CPUs=2 State=UNKNOWN
PartitionName=test Nodes=mgnode Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"

# wait_until SECONDS WHAT COMMAND...: polls COMMAND every 0.2 s.
wait_until() {
  local seconds=$1 what=$2
  shift 2
  local deadline=$((SECONDS + seconds))
  until "$@" >/dev/null 2>&1; do
    [ $SECONDS -lt $deadline ] || fail "timed out after ${seconds} s waiting for $what"
    sleep 0.2
  done
}
t0=$SECONDS
slurmctld -D -i -f "$SLURM_CONF" >"$tmp/log/slurmctld.out" 2>&1 &
ctld_pid=$!
wait_until 30 "slurmctld to answer" sinfo -h
slurmd -D -N mgnode -f "$SLURM_CONF" >"$tmp/log/slurmd.out" 2>&1 &
slurmd_pid=$!
node_idle() { [ "$(sinfo -h -n mgnode -o %t)" = "idle" ]; }
wait_until 60 "node mgnode to be idle" node_idle
echo "cluster up in $((SECONDS - t0)) s (slurmctld $ctld_pid port $ctld_port, slurmd $slurmd_pid port $slurmd_port)"

arch="$src/architectures/experiments"
sweep_args=("$arch/exp01.yaml" "$arch/exp05.yaml" --seeds 42,11 --grid world.metabolism=slow,fast
  --episodes 6000 --max-steps 2000 --test-episodes 2 --test-max-steps 2000
  --checkpoint-every 50)
cd "$tmp"

# 1. The local sweep.
"$mindgraph" sweep "${sweep_args[@]}" --jobs 2 --out local-sweep >local.log 2>&1 ||
  { cat local.log; fail "the local sweep failed"; }
echo "local sweep done at $((SECONDS - t0)) s"

# 2. Through sbatch: one task cancelled mid-run, then resubmitted.
submit() {
  "$mindgraph" sweep "${sweep_args[@]}" --out slurm-sweep --slurm --max-parallel 2 \
    --sbatch-arg=--job-name=mindgraph-sweep-test
}
out=$(submit) || fail "submitting failed: $out"
echo "$out"
job=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["jobs"][-1]["job_id"])' \
  slurm-sweep/slurm/jobs.json)
# Run 0 (EXP01, slow metabolism, seed 42) takes seconds: cancel it once it has checkpoints.
target=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["runs"][0]["folder"])' \
  slurm-sweep/sweep.json)
running() { [ -f "slurm-sweep/$target/run.lock" ] && [ -f "slurm-sweep/$target/checkpoint.bin" ]; }
wait_until 120 "run 0 to be running with a checkpoint" running
sleep 0.5
scancel "${job}_0"
queue_empty() { [ -z "$(squeue -h -j "$job" -o %i)" ]; }
wait_until 240 "job $job to end" queue_empty
echo "first job ended at $((SECONDS - t0)) s"
"$mindgraph" sweep --status slurm-sweep
counts() { python3 -c 'import json,sys; j=json.load(sys.stdin); print(j["total"], j["complete"], j["interrupted"], j["failed"], j["runs"][0]["state"])'; }
got=$("$mindgraph" sweep --status slurm-sweep --json | counts)
[ "$got" = "8 7 1 0 interrupted" ] ||
  fail "after scancel, --status says (total complete interrupted failed run-0) '$got'; expected '8 7 1 0 interrupted' (a cancelled run that had finished first means the runs are too short)"
[ -f "slurm-sweep/$target/checkpoint.bin" ] || fail "the cancelled run left no checkpoint"

out=$(submit) || fail "resubmitting failed: $out"
echo "$out"
case "$out" in
  *"1 array tasks of 8 runs (7 complete)"*) ;;
  *) fail "the resubmission should hold only the cancelled run: $out" ;;
esac
job=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["jobs"][-1]["job_id"])' \
  slurm-sweep/slurm/jobs.json)
wait_until 240 "job $job to end" queue_empty
grep -q "continues from its checkpoint" slurm-sweep/slurm/logs/"${job}"_0.log ||
  fail "the resubmitted run did not continue from its checkpoint: $(cat slurm-sweep/slurm/logs/"${job}"_0.log)"
echo "second job ended at $((SECONDS - t0)) s"

# 3. The same files as the local sweep; --status agrees.
python3 - local-sweep slurm-sweep <<'PY'
import json, os, sys
local, slurm = sys.argv[1], sys.argv[2]
timing = {"wall_time_s", "train_wall_time_s", "test_wall_time_s", "steps_per_second"}
runs = json.load(open(os.path.join(slurm, "sweep.json")))["runs"]
assert len(runs) == 8, len(runs)
assert json.load(open(os.path.join(local, "sweep.json")))["runs"] == runs, "the plans differ"
compared = 0
for run in runs:
    a, b = os.path.join(local, run["folder"]), os.path.join(slurm, run["folder"])
    names = sorted(os.listdir(a))
    assert names == sorted(os.listdir(b)), (run["folder"], names, sorted(os.listdir(b)))
    for name in names:
        if name.endswith(".csv"):
            if open(os.path.join(a, name), "rb").read() != open(os.path.join(b, name), "rb").read():
                sys.exit(f"FAIL: {run['folder']}/{name} differs between the local and the Slurm sweep")
            compared += 1
    ja, jb = (json.load(open(os.path.join(d, "run.json"))) for d in (a, b))
    for k in timing:
        ja.pop(k, None)
        jb.pop(k, None)
    if ja != jb:
        sys.exit(f"FAIL: {run['folder']}/run.json differs (beyond its timings)")
    assert ja["config_hash"] == run["config_hash"]
print(f"{compared} CSV files identical in 8 runs")
PY
got=$("$mindgraph" sweep --status slurm-sweep --json | counts)
[ "$got" = "8 8 0 0 complete" ] || fail "--status after the resubmission: '$got'"
got=$("$mindgraph" sweep --status local-sweep --json | counts)
[ "$got" = "8 8 0 0 complete" ] || fail "--status of the local sweep: '$got'"
out=$(submit) || fail "a third submission failed: $out"
case "$out" in
  *"all 8 runs complete"*) ;;
  *) fail "a complete sweep should submit nothing: $out" ;;
esac

# 4. An --out with a space and a '%': the #SBATCH --output line is quoted (sbatch cut an
# unquoted one at the space and refused the script), and the logs land in that folder.
spaced="$tmp/with space 100%/sweep"
out=$("$mindgraph" sweep "$arch/exp01.yaml" --seeds 42 --episodes 20 --max-steps 200 \
  --test-episodes 1 --test-max-steps 200 --out "$spaced" --slurm \
  --sbatch-arg=--job-name=mindgraph-sweep-test 2>&1) || fail "submitting into '$spaced' failed: $out"
echo "$out"
job=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["jobs"][-1]["job_id"])' \
  "$spaced/slurm/jobs.json")
wait_until 240 "job $job to end" queue_empty
[ -f "$spaced/slurm/logs/${job}_0.log" ] ||
  fail "no log at '$spaced/slurm/logs/${job}_0.log': $(find "$tmp/with space 100%" | head -20)"
got=$("$mindgraph" sweep --status "$spaced" --json | counts)
[ "$got" = "1 1 0 0 complete" ] || fail "--status of the sweep into '$spaced': '$got'"
echo "slurm sweep test passed in $((SECONDS - t0)) s"
