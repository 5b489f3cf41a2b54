#!/usr/bin/env bash
# Reading and mapping a bag against the folder it was written from: `esoc-lam
# map` on the folder (default tests/data/balm_indoor_5m) and on a bag of the
# same scans (tests/ros esoc-write-bag: float32 x, y, z with intensity and
# ring, odometry at the clouds' stamps), its chunks stored in each of
# COMPRESSIONS (default "none lz4 bz2"), each engine on the reference
# backend, medians of 5 runs of /usr/bin/time; and the bags' sizes against
# the folder's. Prints a markdown table.
# Usage: [COMPRESSIONS="none lz4"] bench/bag-vs-folder.sh [DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
input=${1:-tests/data/balm_indoor_5m}
lam=build/host/esoc-lam
[ -x "$lam" ] && [ -x build/tests/esoc-write-bag ] || scripts/build.sh --target esoc-lam esoc-write-bag
work=build/bag-vs-folder
rm -rf "$work" && mkdir -p "$work"
read -r -a compressions <<< "${COMPRESSIONS:-none lz4 bz2}"
sizes=""
for c in "${compressions[@]}"; do
  build/tests/esoc-write-bag --input "$input" --out "$work/$c.bag" --compression "$c" > /dev/null
  sizes+=", $c $(du -h "$work/$c.bag" | cut -f1)"
done
median() { sort -n | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
seconds() {  # the median of 5 runs of esoc-lam map with these flags
  # shellcheck disable=SC2068
  for _ in 1 2 3 4 5; do
    /usr/bin/time -f %e "$lam" map $@ --backend reference --range 5 --out "$work/map.pcd" 2>&1 > /dev/null | tail -n 1
  done | median
}
echo "input: $input ($(du -sh "$input" | cut -f1)); bags${sizes#,}"
header="| engine | folder (s) |" rule="|---|---|"
for c in "${compressions[@]}"; do header+=" bag $c (s) | / folder |"; rule+="---|---|"; done
echo "$header"
echo "$rule"
for engine in paper hash; do
  folder=$(seconds --input "$input" --engine "$engine")
  row="| $engine | $folder |"
  for c in "${compressions[@]}"; do
    bag=$(seconds --bag "$work/$c.bag" --engine "$engine")
    row+=" $bag | $(awk -v b="$bag" -v f="$folder" 'BEGIN {printf "%.2f", b / f}') |"
  done
  echo "$row"
done
