#!/usr/bin/env bash
# The drift comparison over seeds: the paper engine against the hash engine
# without registration and with it (6-DoF, the default; planar) on simulated
# loops with realistic odometry drift, seeds 1-5, at 2 m and 5 m. Prints the
# table rows (map error / coverage); work files go to build/accuracy-seeds.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh --target esoc-lam
lam=build/host/esoc-lam
work=build/accuracy-seeds
mkdir -p "$work"

score() {  # sequence range [map flags]: prints "error / coverage" (evaluate takes the rest from the map)
  local map="$work/map.pcd"
  $lam map --backend reference --input "$1" --range "$2" --floor -0.38 --deskew off --out "$map" "${@:3}" > /dev/null  # the paper's floor
  $lam evaluate "$map" --row x | tail -n 1 | awk -F'|' '{gsub(/ /, "", $3); gsub(/ /, "", $4); print $3 " / " $4}'
}
echo "| seed | paper, 2 m | hash, 2 m | hash + 6-DoF reg., 2 m | paper, 5 m | hash, 5 m | hash + 6-DoF reg., 5 m | hash + planar reg., 5 m |"
echo "|---|---|---|---|---|---|---|---|"
for seed in 1 2 3 4 5; do
  seq="$work/drift_$seed"
  $lam simulate --out "$seq" --seed "$seed" --realistic --sweep-time 0 > /dev/null  # as measured before sweeps
  echo "| $seed | $(score "$seq" 2) | $(score "$seq" 2 --engine hash --registration off) | $(score "$seq" 2 --engine hash)" \
       "| $(score "$seq" 5) | $(score "$seq" 5 --engine hash --registration off) | $(score "$seq" 5 --engine hash)" \
       "| $(score "$seq" 5 --engine hash --registration planar) |"
done
