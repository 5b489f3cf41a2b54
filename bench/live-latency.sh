#!/usr/bin/env bash
# Live latency and drops of esoc_lam_node: starts a master on a free port of
# 127.0.0.1 and the node, plays BAG with rosbag play at RATE (1: as
# recorded), then prints the node's last /diagnostics counts and latency
# (subscription to publication, and the pipeline's share), and stops what it
# started. Usage: bench/live-latency.sh BAG [RATE] [BACKEND] [ENGINE]
# (a bag: build/tests/esoc-write-bag --input SEQ --out BAG --odom-rate 30).
set -euo pipefail
cd "$(dirname "$0")/.."
bag=$1 rate=${2:-1} backend=${3:-reference} engine=${4:-hash}
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
w=$(mktemp -d)
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1 ROS_HOME=$w ROS_LOG_DIR=$w/log
pids=()
trap 'for p in "${pids[@]}"; do kill -INT -- -"$p" 2> /dev/null || true; done' EXIT
setsid rosmaster --core -p "$port" > "$w/master.log" 2>&1 & pids+=($!)
timeout 30 bash -c "until rosnode list > /dev/null 2>&1; do sleep 0.3; done"
setsid build/host/esoc_lam_node _backend:="$backend" _engine:="$engine" _range:=5 > "$w/node.log" 2>&1 & pids+=($!)
timeout 30 bash -c "until rosservice list 2> /dev/null | grep -q publish_map; do sleep 0.3; done"
timeout 600 rosbag play --wait-for-subscribers -q -r "$rate" "$bag" > /dev/null
sleep 2  # the node's heartbeat carries the final counts
timeout 10 rostopic echo -n 1 /diagnostics > "$w/diag.txt"
echo "backend $backend, engine $engine, play rate ${rate}x:"
grep -A1 -E 'key: "?(scans_received|scans_processed|latency_p50_ms|latency_p95_ms|pipeline_p50_ms|pipeline_p95_ms|dropped_queue_full|skipped_no_odometry)"' \
  "$w/diag.txt" | grep -v -- -- | paste - - | sed 's/ *key: //; s/ *value: / /'
