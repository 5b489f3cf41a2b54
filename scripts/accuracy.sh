#!/usr/bin/env bash
# The README's accuracy table: maps simulated and real sequences with the
# paper's parameters at 2 m and 5 m and scores each map and its naive baseline
# with `esoc-lam evaluate`. Prints the table rows; work files go to build/accuracy.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh --target esoc-lam
lam=build/host/esoc-lam
work=build/accuracy
balm=tests/data/balm_indoor_5m
mkdir -p "$work"

# Instantaneous sweeps, as the table was measured before the simulator
# swept (docs/deskew.md has the swept rows), mapped as taken.
$lam simulate --out "$work/clean" --seed 1 --sweep-time 0 > /dev/null
$lam simulate --out "$work/drift" --seed 1 --realistic --sweep-time 0 > /dev/null
$lam simulate --out "$work/tilted" --seed 1 --tilt 8 --sweep-time 0 > /dev/null

echo "| sequence | map error | map coverage | map points | baseline error | baseline coverage | baseline points |"
echo "|---|---|---|---|---|---|---|"
# The paper's floor cut for every row (the hash engine's own default follows
# the platform it finds: none on BALM's hand-held walk, docs/cli.md).
row() {  # label input range [map flags]: evaluate takes the map's settings from the map
  local map="$work/$(echo "$1" | tr ' ,()' '____').pcd"
  $lam map --input "$2" --range "$3" --floor -0.38 --deskew off --out "$map" "${@:4}" > /dev/null
  $lam evaluate "$map" --input "$2" --row "$1" --out "${map%.pcd}.json" | tail -n 1
}
for r in 2 5; do
  row "simulated clean, ${r} m" "$work/clean" "$r" --map-transform planar
  row "simulated clean, hash engine, ${r} m" "$work/clean" "$r" --engine hash --registration off
  row "simulated clean, hash + 6-DoF registration, ${r} m" "$work/clean" "$r" --engine hash
  row "simulated realistic drift, ${r} m" "$work/drift" "$r" --map-transform planar
  row "simulated realistic drift, hash engine, ${r} m" "$work/drift" "$r" --engine hash --registration off
  row "simulated realistic drift, hash + planar registration, ${r} m" "$work/drift" "$r" --engine hash \
    --registration planar
  row "simulated realistic drift, hash + 6-DoF registration, ${r} m" "$work/drift" "$r" --engine hash
  row "simulated 8 deg tilt, planar, ${r} m" "$work/tilted" "$r" --map-transform planar
  row "simulated 8 deg tilt, 6-DoF, ${r} m" "$work/tilted" "$r" --map-transform 6dof
  row "BALM (real), planar, ${r} m" "$balm" "$r" --map-transform planar
  row "BALM (real), 6-DoF, ${r} m" "$balm" "$r" --map-transform 6dof
  row "BALM (real), hash engine, ${r} m" "$balm" "$r" --engine hash --registration off
  row "BALM (real), hash + 6-DoF registration, ${r} m" "$balm" "$r" --engine hash
done
