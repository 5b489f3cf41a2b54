#!/usr/bin/env bash
# Reading and mapping a bag against the folder it was written from: `esoc-lam
# map` on the folder (default tests/data/balm_indoor_5m) and on a bag of the
# same scans (tests/ros esoc-write-bag: float32 x, y, z with intensity and
# ring, odometry at the clouds' stamps), each engine on the reference
# backend, medians of 5 runs of /usr/bin/time; and the bag's size against
# the folder's. Prints a markdown table. Usage: bench/bag-vs-folder.sh [DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
input=${1:-tests/data/balm_indoor_5m}
lam=build/host/esoc-lam
[ -x "$lam" ] && [ -x build/tests/esoc-write-bag ] || scripts/build.sh --target esoc-lam esoc-write-bag
work=build/bag-vs-folder
rm -rf "$work" && mkdir -p "$work"
build/tests/esoc-write-bag --input "$input" --out "$work/scans.bag" > /dev/null
median() { sort -n | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
echo "input: $input ($(du -sh "$input" | cut -f1)), bag $(du -h "$work/scans.bag" | cut -f1)"
echo "| engine | folder (s) | bag (s) | bag / folder |"
echo "|---|---|---|---|"
for engine in paper hash; do
  for source in "--input $input" "--bag $work/scans.bag"; do
    # shellcheck disable=SC2086
    for _ in 1 2 3 4 5; do
      /usr/bin/time -f %e "$lam" map $source --engine "$engine" --backend reference --range 5 --out "$work/map.pcd" \
        2>&1 > /dev/null | tail -n 1
    done | median > "$work/${source%% *}.s"
  done
  folder=$(cat "$work/--input.s") bag=$(cat "$work/--bag.s")
  echo "| $engine | $folder | $bag | $(awk -v b="$bag" -v f="$folder" 'BEGIN {printf "%.2f", b / f}') |"
done
