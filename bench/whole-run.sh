#!/usr/bin/env bash
# Whole-run cost: `esoc-lam map` on a 390-scan simulated sequence at 5 m, for
# each engine and backend, against reading the same files and the sum of the
# per-scan pipeline latencies (the report's latency_ms). Medians of 5 runs of
# /usr/bin/time; prints a markdown table. Usage: bench/whole-run.sh [ESOC_LAM]
set -euo pipefail
cd "$(dirname "$0")/.."
lam=${1:-build/host/esoc-lam}
work=build/whole-run
mkdir -p "$work"
[ -d "$work/seq" ] || "$lam" simulate --out "$work/seq" --scans 390 --seed 1 > /dev/null
median() { sort -n | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
cat_s=$(for _ in 1 2 3 4 5; do /usr/bin/time -f %e cat "$work"/seq/velodyne/* 2>&1 > /dev/null; done | median)
echo "| engine | backend | whole run (s) | read the files (s) | sum of scan latencies (s) | ratio | peak RSS (MB) |"
echo "|---|---|---|---|---|---|---|"
# The program cache (host/opencl/program_cache.hpp) is warm after the first
# OpenCL run; the last row is the same run without it.
cache=$(mktemp -d)
for config in "paper reference" "paper opencl" "hash reference" "hash opencl" "hash opencl off"; do
  read -r engine backend cached <<< "$config"
  [ "${cached:-}" = off ] && program_cache=off || program_cache=$cache
  runs=$(for _ in 1 2 3 4 5; do
    ESOC_PROGRAM_CACHE=$program_cache /usr/bin/time -f "%e %M" "$lam" map --engine "$engine" --backend "$backend" \
      --range 5 --input "$work/seq" --out "$work/map.pcd" --report "$work/report.json" 2>&1 > /dev/null | tail -n 1
  done)
  wall=$(echo "$runs" | awk '{print $1}' | median)
  rss=$(echo "$runs" | awk '{print $2}' | median)
  scans=$(grep -o '"latency_ms":[0-9.e+-]*' "$work/report.json" | cut -d: -f2 | awk '{s += $1} END {printf "%.3f", s / 1000}')
  ratio=$(awk -v w="$wall" -v c="$cat_s" -v s="$scans" 'BEGIN {printf "%.2f", w / (c + s)}')
  echo "| $engine | $backend${cached:+ (program cache off)} | $wall | $cat_s | $scans | $ratio | $((rss / 1024)) |"
done
rm -rf "$cache"
