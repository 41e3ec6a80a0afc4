#!/usr/bin/env bash
# The ros1 driver live, on a real ROS master: ros1_online_test.sh CASE CLI BAGTOOL NODE REPORT
#   faults    `orfield serve` (IOr/Bez, the ros1 driver) against orfield_ros1_test_node, which
#             replays a simulated sequence as a vehicle at 10 Hz: a path for each scan, in the
#             map frame, starting at the ego; markers and status; then the scans stop, malformed
#             PointCloud2s (no z, a wrong point_step, NaN points) and a pose jump. SIGTERM ends
#             serve with exit 130 and its summary. Appends the IOr/Bez latency to REPORT.
#   watchdog  the same with --deadline-ms 1: every planner is too slow, the watchdog fires.
#   deep      DOr/Bez (the deep field source): appends its latency to REPORT, asserts nothing
#             about it (timings are reported, not tested).
# rosmaster --core runs on a free loopback port (ROS_MASTER_URI=http://127.0.0.1:PORT), with
# ROS_HOME / ROS_LOG_DIR in a temporary folder; every wait has a timeout and the EXIT trap stops
# everything started here. Exits 77 (ctest SKIP_RETURN_CODE) with the reason where ROS 1 or
# `orfield serve` is absent; ORFIELD_REQUIRE_ROS=1 turns that into a failure. REPORT is rewritten
# (one table row: scans, paths, scans without a path, median / p95 / max scan-to-path ms).
set -uo pipefail
case_name=$1
cli=$(realpath "$2")
bagtool=$(realpath "$3")
node=$(realpath "$4")
report=$5
src_dir=$(cd "$(dirname "$0")/../../.." && pwd)

skip() {
  if [ "${ORFIELD_REQUIRE_ROS:-0}" = 1 ]; then echo "FAIL (ORFIELD_REQUIRE_ROS=1): $*"; exit 1; fi
  echo "SKIP: $*"
  exit 77
}
command -v rosmaster >/dev/null 2>&1 || skip "rosmaster not found (ros-core; scripts/install-deps.sh)"
command -v python3 >/dev/null 2>&1 || skip "python3 not found"
help=$("$cli" --help 2>&1) || { echo "FAIL: $cli --help exited non-zero: $help"; exit 1; }
grep -qE '^ +serve ' <<<"$help" || skip "this orfield has no serve subcommand"

tmp=$(mktemp -d /tmp/orfield_ros1_online.XXXXXX)
pids=()
stop_all() {
  local i pid
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    pid=${pids[$i]}
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null
  done
  [ -n "${watchdog:-}" ] && kill "$watchdog" 2>/dev/null
  rm -rf "$tmp"
}
trap stop_all EXIT
trap 'exit 143' TERM INT
(sleep 270 && kill -TERM $$) >/dev/null 2>&1 &
watchdog=$!

fail() {
  echo "FAIL: $*"
  for f in "$tmp"/serve.txt "$tmp"/master.txt; do
    [ -f "$f" ] && { echo "--- $f (tail)"; tail -n 25 "$f"; }
  done
  exit 1
}

export ROS_HOME="$tmp/ros" ROS_LOG_DIR="$tmp/ros/log" ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1
mkdir -p "$ROS_LOG_DIR"
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://127.0.0.1:$port"
rosmaster --core -p "$port" >"$tmp/master.txt" 2>&1 &
pids+=($!)
master_up() {
  python3 - "$ROS_MASTER_URI" <<'PY' >/dev/null 2>&1
import sys, xmlrpc.client
xmlrpc.client.ServerProxy(sys.argv[1]).getPid("/orfield_test")
PY
}
for _ in $(seq 150); do master_up && break; sleep 0.1; done
master_up || fail "rosmaster did not answer on $ROS_MASTER_URI within 15 s"

timeout 120 "$cli" simulate "$src_dir/configs/sim/european.yaml" --out "$tmp/sim" --frames 70 \
  >"$tmp/sim.txt" 2>&1 || { cat "$tmp/sim.txt"; fail "orfield simulate exited non-zero"; }
timeout 60 "$bagtool" write "$tmp/sim/sequences/00" "$tmp/00.bag" >"$tmp/bag.txt" 2>&1 ||
  { cat "$tmp/bag.txt"; fail "orfield-bag write exited non-zero"; }

# Timing for release code; the asan build (ORFIELD_TEST_TIME_SCALE, about three times slower code)
# stretches the budget and the deadline and slows the vehicle down by that factor.
scale=${ORFIELD_TEST_TIME_SCALE:-1}
rate=$(python3 -c "print(10 / $scale)")
cat >"$tmp/serve.yaml" <<YAML
name: ros1_online
seed: 7
driver: {plugin: ros1, message_timeout_s: 0.5}
observation: {free_space: geometric, route_alignment: causal}
evaluation: {time_budget_ms: $((50 * scale))}
fields:
  IOr: {plugin: initial}
  DOr: {plugin: deep}
planners:
  Bez: {plugin: field_bezier}
ablation: [[IOr, Bez], [DOr, Bez]]
YAML

method=IOr/Bez
deadline=$((100 * scale))
phase=faults
case "$case_name" in
  faults) ;;
  watchdog) deadline=1 phase=slow ;;
  deep) method=DOr/Bez phase=normal ;;
  *) fail "unknown case $case_name" ;;
esac
"$cli" serve "$tmp/serve.yaml" --method "$method" --deadline-ms "$deadline" --out "$tmp/run" \
  --log-level info >"$tmp/serve.txt" 2>&1 &
serve_pid=$!
pids+=($serve_pid)

printf '| method | scans | paths | dropped | median ms | p95 ms | max ms |\n|---|---|---|---|---|---|---|\n' >"$report"
timeout 150 "$node" __name:=orfield_test_vehicle --bag "$tmp/00.bag" --phase "$phase" --scans 40 \
  --rate "$rate" --report "$report" --label "$method (deadline $deadline ms)" --stamps "$tmp/stamps.txt" \
  >"$tmp/node.txt" 2>&1
node_rc=$?
cat "$tmp/node.txt"
kill -0 "$serve_pid" 2>/dev/null || fail "orfield serve ended early"
kill -TERM "$serve_pid"
serve_rc=0
for _ in $(seq 100); do kill -0 "$serve_pid" 2>/dev/null || break; sleep 0.1; done
wait "$serve_pid"
serve_rc=$?
echo "orfield serve exited $serve_rc after SIGTERM"
[ -f "$tmp/run/serve_summary.json" ] && cat "$tmp/run/serve_summary.json" && echo
if [ "$case_name" = deep ]; then
  echo "PASS (report only: node exit $node_rc)"
  exit 0
fi
[ "$node_rc" -eq 0 ] || fail "the vehicle's checks failed (exit $node_rc)"
[ "$serve_rc" -eq 130 ] || fail "orfield serve exited $serve_rc after SIGTERM, expected 130"
[ -s "$tmp/run/serve.jsonl" ] || fail "no serve.jsonl"
[ "$phase" = slow ] && { echo "PASS"; exit 0; }
# Nothing goes missing between the vehicle and serve: every scan of the normal phase is a cycle of
# serve.jsonl or one of the scans serve counts as dropped (the driver keeps the newest scan), and
# every cycle that planned in time (outcome "path") got its path to the vehicle.
python3 - "$tmp/stamps.txt" "$tmp/run/serve.jsonl" <<'PY' || fail "serve's record and what the vehicle saw disagree"
import json, sys
scans = [(t, a == "1") for t, a in (line.split() for line in open(sys.argv[1]))]
recs = [json.loads(line) for line in open(sys.argv[2])]
frames = [r for r in recs if r["frame"] >= 0]
t0, t1 = float(scans[0][0]), float(scans[-1][0])
inside = [r for r in frames if t0 - 2e-3 <= r["stamp_s"] <= t1 + 2e-3]
after = [r for r in frames if r["stamp_s"] > t1 + 2e-3][:1]  # a gap at the end shows here
dropped = sum(r["dropped"] for r in inside + after)
missing, planned, no_pose = 0, 0, 0
for text, answered in scans:
    t = float(text)
    rs = [r for r in inside if abs(r["stamp_s"] - t) < 2e-3]
    if not rs:
        # consumed but its pose was not there in time: a timeout naming the scan's stamp
        if any(text in r["error"] for r in recs):
            no_pose += 1
        else:
            missing += 1
        continue
    if any(r["outcome"] == "path" for r in rs):
        planned += 1
        if not answered:
            sys.exit(f"the scan at {t:.6f} was planned in time (outcome path) but no path arrived")
if missing > dropped:
    sys.exit(f"{missing} scans never became a cycle but serve counts only {dropped} dropped")
print(f"accounting: {len(scans)} scans, {planned} planned in time (every path arrived), "
      f"{len(scans) - planned - missing - no_pose} late/failed cycles, {no_pose} without a pose "
      f"in time, {missing} dropped by serve (counted: {dropped})")
PY
echo "PASS"
