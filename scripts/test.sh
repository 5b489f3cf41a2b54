#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds with the tests, and
# runs them with ctest (the kernels on PoCL, the real data from tests/data,
# the MCAP output read by the mcap library too).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/python-tools.sh  # the independent MCAP reader
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
