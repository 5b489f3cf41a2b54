#!/usr/bin/env bash
# The demo: installs what is missing, builds, simulates an RS-16 driven round a
# furnished room, and maps it with the paper's parameters on OpenCL (PoCL).
# Writes build/demo/map.pcd and build/demo/report.json.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh --target esoc-lam
mkdir -p build/demo
build/host/esoc-lam simulate --out build/demo/sequence --seed 1
build/host/esoc-lam map --input build/demo/sequence --out build/demo/map.pcd --report build/demo/report.json "$@"
