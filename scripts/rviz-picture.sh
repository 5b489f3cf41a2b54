#!/usr/bin/env bash
# Draws docs/rviz.png: RViz (software GL under Xvfb) showing the map and the
# trajectory that esoc_lam_node publishes while rosbag play replays a
# simulated --realistic loop (drifting odometry; registration keeps the map
# right), all through ros/esoc_lam/launch/esoc_lam.launch. Starts its own
# master on a free port of 127.0.0.1 and stops everything it started.
# Installs RViz, Xvfb and ImageMagick (for the screenshot) when missing.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh rviz xvfb imagemagick
scripts/build.sh --target esoc-lam esoc_lam_node esoc-write-bag
work=build/rviz-picture
rm -rf "$work" && mkdir -p "$work"
build/host/esoc-lam simulate --out "$work/seq" --realistic --seed 1 > /dev/null
build/tests/esoc-write-bag --input "$work/seq" --out "$work/loop.bag" --odom-rate 30

port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
display=:$((90 + RANDOM % 9))
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1 ROS_HOME="$PWD/$work" ROS_LOG_DIR="$PWD/$work/log"
export ROS_PACKAGE_PATH="$PWD/build/ros:${ROS_PACKAGE_PATH:-/usr/share}" DISPLAY=$display LIBGL_ALWAYS_SOFTWARE=1
pids=()
trap 'for p in "${pids[@]}"; do kill -INT -- -"$p" 2> /dev/null || true; done; sleep 2;
      for p in "${pids[@]}"; do kill -KILL -- -"$p" 2> /dev/null || true; done' EXIT
setsid Xvfb "$display" -screen 0 1280x800x24 > "$work/xvfb.log" 2>&1 & pids+=($!)
setsid roslaunch esoc_lam esoc_lam.launch bag:="$PWD/$work/loop.bag" rviz:=true backend:=reference \
  > "$work/launch.log" 2>&1 & pids+=($!)
# The bag plays for about a minute; then the last map is on screen.
timeout 300 bash -c "until grep -q 'play-.* process has finished' '$work/launch.log'; do sleep 1; done" ||
  { tail -30 "$work/launch.log"; exit 1; }
sleep 5
import -window root docs/rviz.png
echo "wrote docs/rviz.png"
