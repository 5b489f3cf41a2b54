#!/usr/bin/env bash
# Runs every benchmark, the peers included, and writes bench/RESULTS.md:
# medians of 5 repetitions, ratios against each peer from this same run, the
# targets, and the machine. Installs Google Benchmark, PCL, OctoMap and Open3D when
# missing (Debian packages; PCL is large).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh libbenchmark-dev libpcl-dev liboctomap-dev libopen3d-dev
scripts/build.sh --target esoc-bench
build/bench/esoc-bench --benchmark_repetitions=5 --benchmark_min_time=0.3 --benchmark_report_aggregates_only=true \
  --results bench/RESULTS.md "$@"
echo "wrote bench/RESULTS.md"
