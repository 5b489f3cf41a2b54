#!/usr/bin/env bash
# PoCL on a cold kernel cache with scans of changing size: 50 simulated scans,
# each cut to a different point count (with the gate off, so that every one
# not at a visited place is mapped), mapped by the hash engine on OpenCL with a new empty
# POCL_CACHE_DIR (and program cache). Prints p50/p95/max of the integrated scans' latencies from
# the report. Usage: bench/fresh-cache.sh [ESOC_LAM]
set -euo pipefail
cd "$(dirname "$0")/.."
lam=${1:-build/host/esoc-lam}
work=build/fresh-cache
rm -rf "$work" && mkdir -p "$work"
"$lam" simulate --out "$work/sim" --seed 3 > /dev/null
mkdir -p "$work/seq/velodyne"
: > "$work/seq/poses.txt"
for i in $(seq 0 49); do
  src=$(printf '%s/sim/velodyne/%06d.bin' "$work" $((i * 8)))
  points=$((12000 + (i * 7919) % 16000))  # 50 different counts from 12k to 28k
  head -c $((points * 16)) "$src" > "$(printf '%s/seq/velodyne/%06d.bin' "$work" "$i")"
  sed -n "$((i * 8 + 1))p" "$work/sim/poses.txt" >> "$work/seq/poses.txt"
done
cache=$(mktemp -d)
POCL_CACHE_DIR=$cache ESOC_PROGRAM_CACHE=$cache/esoc-lam "$lam" map --engine hash --backend opencl --range 5 --gate-translation 0 --gate-rotation 0 \
  --input "$work/seq" --out "$work/map.pcd" --report "$work/report.json" > /dev/null
rm -rf "$cache"
# One report line per scan.
grep '"outcome":"integrated"' "$work/report.json" | grep -o '"latency_ms":[0-9.e+-]*' | grep -o '[0-9.e+-]*$' | sort -g |
  awk '{v[NR] = $1} END {printf "integrated scans %d: p50 %.2f ms, p95 %.2f ms, max %.2f ms\n", NR, v[int(NR * 0.5 + 0.5)], v[int(NR * 0.95 + 0.5)], v[NR]}'
