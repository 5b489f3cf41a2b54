#!/usr/bin/env bash
# Configures and builds esoc-lam in build/ (Release unless BUILD_TYPE says
# otherwise; warnings as errors when ESOC_WERROR=ON). Arguments go to the
# build step, e.g. --target esoc-lam.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" -DESOC_WERROR="${ESOC_WERROR:-OFF}" > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j "$(nproc)" "$@" >> build.log 2>&1 || { tail -50 build.log; exit 1; }
