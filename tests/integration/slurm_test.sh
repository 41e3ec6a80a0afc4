#!/usr/bin/env bash
# A real one-node Slurm cluster on loopback, one per case: slurm_test.sh CASE ORFIELD_BINARY
#   array_merge    `orfield slurm` submits a 3-task ablation array and its merge; the merged rows
#                  equal a single-process run's rows (times aside).
#   cancel_resume  one task is cancelled mid-run (scancel) and resubmitted (`--tasks 1`); the
#                  resumed shard loses and duplicates nothing and the merge equals the single run.
# munged, slurmctld and slurmd run from a temporary folder (own key, socket, ports, state, spool,
# logs), every wait has a timeout, and the EXIT trap stops everything started here. Exits 77
# (ctest SKIP_RETURN_CODE) with the reason when Slurm cannot run here (packages absent, not
# root); ORFIELD_REQUIRE_SLURM=1 turns that skip into a failure.
set -uo pipefail
case_name=$1
cli=$(realpath "$2")
src_dir=$(cd "$(dirname "$0")/../.." && pwd)

skip() {
  if [ "${ORFIELD_REQUIRE_SLURM:-0}" = 1 ]; then echo "FAIL (ORFIELD_REQUIRE_SLURM=1): $*"; exit 1; fi
  echo "SKIP: $*"
  exit 77
}
[ "$(id -u)" -eq 0 ] || skip "not root: munged and slurmd run as root here (SlurmUser=root)"
for tool in munged mungekey slurmctld slurmd sbatch scontrol scancel squeue sinfo python3 timeout flock; do
  command -v "$tool" >/dev/null 2>&1 || skip "$tool not found (scripts/install-deps.sh installs slurm-wlm and munge)"
done

tmp=$(mktemp -d /tmp/orfield_slurm.XXXXXX)
chmod 755 "$tmp"  # munged requires every folder above its socket to be searchable by all
marker="ORFIELD_SLURM_TEST_RUN=$tmp"  # in the environment of every process this test starts
export SLURM_CONF="$tmp/slurm.conf"
started=0
t0=$(date +%s)
# A bound on the whole case below ctest's TIMEOUT, so that the EXIT trap always gets to run.
trap 'exit 143' TERM INT
(sleep 200 && kill -TERM $$) >/dev/null 2>&1 &
watchdog=$!

fail() {
  echo "FAIL: $*"
  for f in "$tmp"/log/slurmctld.log "$tmp"/log/slurmd.log "$tmp"/munge/munged.log "$tmp"/run/slurm/*.log; do
    [ -f "$f" ] && { echo "--- $f (tail)"; tail -n 15 "$f"; }
  done
  exit 1
}

# Stops what this test started: its jobs, slurmd, slurmctld, munged, then any process left that
# carries this test's marker (a job's orfield, a slurmstepd).
stop_all() {
  t_stop=$(date +%s)
  if [ "$started" = 1 ]; then
    timeout 10 scancel --full --quiet --user root >/dev/null 2>&1
    for _ in $(seq 20); do
      [ -z "$(timeout 5 squeue -h -o %A 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
  for pidfile in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munge/munged.pid"; do
    [ -s "$pidfile" ] || continue
    pid=$(cat "$pidfile")
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null
  done
  for env_file in $(grep -lzxF "$marker" /proc/[0-9]*/environ 2>/dev/null); do
    pid=${env_file#/proc/}
    pid=${pid%/environ}
    [ "$pid" = $$ ] || kill -KILL "$pid" 2>/dev/null
  done
  kill "$watchdog" 2>/dev/null
  rm -rf "$tmp"
  echo "stopped in $(($(date +%s) - t_stop)) s"
}
trap stop_all EXIT

# wait_for SECONDS WHAT COMMAND...: polls COMMAND every 0.2 s until it succeeds.
wait_for() {
  local limit=$1 what=$2
  shift 2
  local end=$(($(date +%s) + limit))
  until "$@"; do
    [ "$(date +%s)" -lt "$end" ] || fail "timed out after ${limit}s waiting for $what"
    sleep 0.2
  done
}

free_ports() {
  python3 -c 'import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])'
}

write_slurm_conf() {
  local ctld_port slurmd_port node
  read -r ctld_port slurmd_port < <(free_ports)
  # The node as this machine is: CPUs, sockets, cores, threads, RealMemory.
  node=$(slurmd -C | head -1 | tr ' ' '\n' | grep -E '^(CPUs|Boards|SocketsPerBoard|CoresPerSocket|ThreadsPerCore|RealMemory)=' | tr '\n' ' ')
  [ -n "$node" ] || fail "slurmd -C printed no node configuration"
  cat >"$SLURM_CONF" <<EOF
ClusterName=orfieldtest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/sock/munge.socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
SchedulerParameters=sched_interval=2,bf_interval=2
MinJobAge=600
KillWait=5
SlurmctldDebug=info
SlurmdDebug=info
NodeName=orfnode NodeHostname=$(hostname) NodeAddr=127.0.0.1 $node State=UNKNOWN
PartitionName=test Nodes=orfnode Default=YES MaxTime=10 State=UP
EOF
}

node_idle() { [ "$(timeout 5 sinfo -h -n orfnode -o %t 2>/dev/null)" = idle ]; }

start_cluster() {
  mkdir -p "$tmp"/{munge,sock,state,spool,log,run}
  chmod 700 "$tmp/munge"
  chmod 755 "$tmp/sock"
  mungekey -c -k "$tmp/munge/munge.key" || fail "mungekey could not create a key"
  env "$marker" munged --key-file="$tmp/munge/munge.key" --socket="$tmp/sock/munge.socket" \
    --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munge/munged.log" \
    --seed-file="$tmp/munge/munged.seed" || fail "munged did not start"
  write_slurm_conf
  started=1
  env "$marker" slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
  env "$marker" slurmd -f "$SLURM_CONF" -N orfnode || fail "slurmd did not start"
  wait_for 60 "the node to be idle" node_idle
  echo "cluster up in $(($(date +%s) - t0)) s"
}

# job_state ID: the first JobState of a job (or of an array's tasks).
job_state() { timeout 10 scontrol -o show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -1 | cut -d= -f2; }
job_ended() { case "$(job_state "$1")" in COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | PREEMPTED | DEADLINE | BOOT_FAIL) return 0 ;; esac; return 1; }
job_running() { [ "$(job_state "$1")" = RUNNING ]; }

# The town the cases run: Field-Bezier on two fields, no pictures. The 10 s budget keeps the rows
# deterministic on a loaded machine: Field-Bezier stops at its candidates, never at the clock.
write_config() {
  cat >"$tmp/town.yaml" <<EOF
name: slurm_town
seed: 7
driver: {plugin: sim, config: $src_dir/configs/sim/european.yaml, seed: 7, frames: $1}
observation: {free_space: labels, route_alignment: causal}
evaluation: {metrics: paper, time_budget_ms: 10000, viz_every: 0}
fields:
  IOr: {plugin: initial}
  Ne: {plugin: nearest}
planners:
  Bez: {plugin: field_bezier}
ablation: [[IOr, Bez], [Ne, Bez]]
EOF
}

# The single-process run the merged rows must equal.
reference_run() {
  "$cli" ablate "$tmp/town.yaml" --out "$tmp/single" --no-progress --log-level warn >"$tmp/single.txt" 2>&1 ||
    { cat "$tmp/single.txt"; fail "the single-process ablate exited non-zero"; }
}

# submit ARGS...: `orfield slurm` into $tmp/run; sets array_id and merge_id.
submit() {
  local out
  out=$(env "$marker" "$cli" slurm "$tmp/town.yaml" --shards 3 --out "$tmp/run" --time 5 "$@" 2>&1) ||
    fail "orfield slurm exited non-zero: $out"
  echo "$out"
  array_id=$(sed -n 's/^array job: \([0-9]*\) .*/\1/p' <<<"$out")
  merge_id=$(sed -n 's/^merge job: \([0-9]*\) .*/\1/p' <<<"$out")
  [ -n "$array_id" ] && [ -n "$merge_id" ] || fail "no job ids in: $out"
}

# compare_rows A.jsonl B.jsonl [shard I/N]: the rows (times aside) are equal, each (frame, pair)
# once; with a shard, A is compared with the rows of B's frames that belong to shard I of N.
compare_rows() {
  python3 - "$@" <<'EOF' || fail "rows differ: $*"
import json, sys
def rows(path):
    out = []
    with open(path) as f:
        for line in f:
            r = json.loads(line)
            r.pop("times", None)
            out.append(r)
    keys = [(r["sequence"], r["frame"], r["pair"]) for r in out]
    if len(keys) != len(set(keys)):
        sys.exit(f"{path}: a (sequence, frame, pair) appears twice")
    return sorted(out, key=lambda r: (r["sequence"], r["frame"], r["pair"]))
a, b = rows(sys.argv[1]), rows(sys.argv[2])
if len(sys.argv) > 3:
    i, n = map(int, sys.argv[3].split("/"))
    frames = sorted({r["frame"] for r in b})
    mine = {f for k, f in enumerate(frames) if k % n == i}
    b = [r for r in b if r["frame"] in mine]
if not a or a != b:
    sys.exit(f"{len(a)} rows in {sys.argv[1]} vs {len(b)} expected")
print(f"rows equal: {len(a)} ({sys.argv[1]})")
EOF
}

complete_rows() {
  local n=0
  [ -f "$1" ] && n=$(grep -c '}$' "$1")
  echo "${n:-0}"
}

case "$case_name" in
  array_merge)
    write_config 12
    start_cluster
    submit
    reference_run
    wait_for 120 "merge job $merge_id" job_ended "$merge_id"
    [ "$(job_state "$merge_id")" = COMPLETED ] || fail "merge job $merge_id ended $(job_state "$merge_id")"
    for i in 0 1 2; do
      [ "$(job_state "${array_id}_$i")" = COMPLETED ] || fail "task ${array_id}_$i ended $(job_state "${array_id}_$i")"
    done
    grep -q '^#SBATCH --array=0-2$' "$tmp/run/slurm/array.sbatch" || fail "array.sbatch has no --array=0-2"
    compare_rows "$tmp/run/merged/metrics.jsonl" "$tmp/single/metrics.jsonl"
    [ "$(wc -l <"$tmp/run/merged/results.csv")" -eq 25 ] || fail "expected 24 rows in merged/results.csv"
    for f in summary.md summary.tex timing.md; do [ -s "$tmp/run/merged/$f" ] || fail "merged/$f missing"; done
    ;;
  cancel_resume)
    write_config 120
    start_cluster
    submit
    shard1="$tmp/run/shard_1/metrics.jsonl"
    # Cancel task 1 once it has finished some frames but not all (40 frames, 2 rows each).
    shard1_has_rows() { [ "$(complete_rows "$shard1")" -ge 4 ]; }
    wait_for 90 "task ${array_id}_1 to write rows" shard1_has_rows
    job_running "${array_id}_1" || fail "task ${array_id}_1 is $(job_state "${array_id}_1"), not running"
    timeout 10 scancel "${array_id}_1" || fail "scancel ${array_id}_1 failed"
    wait_for 30 "task ${array_id}_1 to be cancelled" job_ended "${array_id}_1"
    # The folder lock (flock) is released when the killed orfield is gone.
    wait_for 30 "shard 1's folder lock to be released" flock -n "$tmp/run/shard_1/.lock" true
    [ "$(job_state "${array_id}_1")" = CANCELLED ] || fail "task 1 ended $(job_state "${array_id}_1"), not CANCELLED"
    before=$(complete_rows "$shard1")
    echo "task 1 cancelled with $before of 80 rows"
    [ "$before" -lt 80 ] || fail "task 1 had finished before it was cancelled ($before rows)"
    # The merge can never run now (afterok), so Slurm removes it (--kill-on-invalid-dep).
    wait_for 30 "the first merge $merge_id to be cancelled" job_ended "$merge_id"
    [ "$(job_state "$merge_id")" = CANCELLED ] || fail "first merge ended $(job_state "$merge_id")"
    first_array=$array_id
    others_ended() { job_ended "${first_array}_0" && job_ended "${first_array}_2"; }
    wait_for 120 "tasks 0 and 2" others_ended
    for i in 0 2; do
      [ "$(job_state "${first_array}_$i")" = COMPLETED ] || fail "task $i ended $(job_state "${first_array}_$i")"
    done
    submit --tasks 1
    tasks=$(timeout 10 scontrol -o show job "$array_id" | grep -o 'ArrayTaskId=[0-9]*' | tr '\n' ' ')
    [ "$tasks" = "ArrayTaskId=1 " ] || fail "the resubmission holds '$tasks', not task 1 alone"
    wait_for 120 "merge job $merge_id" job_ended "$merge_id"
    [ "$(job_state "$merge_id")" = COMPLETED ] || fail "second merge $merge_id ended $(job_state "$merge_id")"
    # The resumed task kept exactly the frames complete at the cancel and evaluated the rest.
    resumed=$(sed -n 's/.*frames evaluated: \([0-9]*\) (resumed: \([0-9]*\)).*/\1 \2/p' "$tmp/run/slurm/shard_1.log")
    read -r evaluated kept <<<"$resumed"
    echo "resubmitted task 1: evaluated ${evaluated:-?}, resumed ${kept:-?} frames"
    [ "${kept:-0}" -ge 2 ] && [ $((kept * 2)) -eq "$before" ] && [ $((evaluated + kept)) -eq 40 ] ||
      { cat "$tmp/run/slurm/shard_1.log"; fail "task 1 did not resume its $before rows and finish the 40 frames"; }
    reference_run
    compare_rows "$shard1" "$tmp/single/metrics.jsonl" 1/3
    compare_rows "$tmp/run/merged/metrics.jsonl" "$tmp/single/metrics.jsonl"
    ;;
  *) fail "unknown case $case_name" ;;
esac
echo "PASS: $case_name in $(($(date +%s) - t0)) s"
