#!/usr/bin/env bash
# CI's other build: the whole suite built with Clang under AddressSanitizer +
# UndefinedBehaviorSanitizer, warnings as errors (GCC's warnings and the
# suite under GCC are scripts/test.sh's), with the fuzz targets, which then
# run for a minute each (scripts/fuzz.sh). One build for all three
# concerns: a build of the suite takes most of CI's time on two cores.
# Build tree: build-asan/. Installs clang when missing.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh clang
scripts/python-tools.sh

variant() {  # name, ctest's -E pattern (or ""), then cmake arguments
  local dir="build-$1" exclude="$2"
  shift 2
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DESOC_WERROR=ON -DESOC_BUILD_BENCHMARKS=OFF "$@" \
    > "$dir.log" 2>&1 || { cat "$dir.log"; exit 1; }
  cmake --build "$dir" -j "$(nproc)" >> "$dir.log" 2>&1 || { grep -E "error|warning" "$dir.log" | head -50; exit 1; }
  ctest --test-dir "$dir" -j "$(nproc)" ${exclude:+-E "$exclude"} > "$dir-test.log" 2>&1 || { grep -E "Failed|\*\*\*|ERROR" "$dir-test.log"; exit 1; }
  echo "$dir: $(grep 'tests passed' "$dir-test.log")"
}

# PoCL's compiler and its work threads allocate for the process's lifetime:
# leaks are not what this run looks for. The accuracy suite (map error and
# coverage over whole simulated loops: the engines' code, which the
# pipeline and engine tests run here on shorter sequences) runs under GCC
# only (scripts/test.sh): under the sanitizers its 3 cases took 141 s (70 s
# of the run on two cores). So does the turn-in-place seed set: ten seeds
# of the code Sweeps.ATurningRobotsSmearedSweepsMapAsInstantaneousOnes runs
# here once. The out-of-memory case runs the CLI under `ulimit -v`, where no
# sanitized process starts (ASan reserves terabytes of shadow address space).
source scripts/sanitizer-build.sh
CC=clang CXX=clang++ ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 \
  variant asan '^(Accuracy\.|Seeds/TurnsInPlace\.|CliBounds\.AnAllocationThatFails)' "${sanitizer_build[@]}"
BUILD=build-asan scripts/fuzz.sh 60
