#!/usr/bin/env bash
# Configures once and builds into build/ (parallel, 2 jobs by default; COGDDN_JOBS changes it).
#   build.sh           everything: programs, studio, tests, benchmarks
#   build.sh --main    only the `cogddn` program (the main job), without configuring the tests
# A tree configured by --main is reconfigured (not rebuilt) when everything is asked for.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs="${COGDDN_JOBS:-2}"
if [ "${1:-}" = "--main" ]; then
  [ -f build/build.ninja ] ||
    cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCOGDDN_BUILD_TESTS=OFF -DCOGDDN_BUILD_BENCH=OFF
  cmake --build build -j"$jobs" --target cogddn
  exit 0
fi
if [ ! -f build/build.ninja ] || grep -q "^COGDDN_BUILD_TESTS:BOOL=OFF" build/CMakeCache.txt; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCOGDDN_BUILD_TESTS=ON -DCOGDDN_BUILD_BENCH=ON
fi
cmake --build build -j"$jobs"
