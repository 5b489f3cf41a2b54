#!/usr/bin/env bash
# esoc-lam's scan-to-map odometry beside KISS-ICP and small_gicp on the same
# scans (bench/odometry_peers.py), each single-threaded, scored by the
# project's evaluator and cross-checked with evo: MulRan's real keyframes and
# a simulated street at 10 m/s. The peers come from PyPI; where it is not
# reachable their rows say "not installed". Writes bench/PEERS.md.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh --target esoc-lam
python3 -m pip install --quiet kiss-icp small-gicp evo 2>/dev/null || echo "PyPI not reachable: the peers' rows say so"
work=build/peers
mkdir -p "$work"
build/host/esoc-lam simulate --out "$work/street" --scene street --seed 1 --realistic > /dev/null
{
  echo "# Odometry peers"
  echo
  echo "Written by \`bench/run-peers.sh\` on $(date -u +%F) ($(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'))."
  echo
  python3 bench/odometry_peers.py tests/data/mulran_seosan01 --gt tests/data/mulran_seosan01/gt_poses.txt
  echo
  python3 bench/odometry_peers.py "$work/street" --gt "$work/street/gt_poses.txt"
} > bench/PEERS.md
cat bench/PEERS.md
