#!/usr/bin/env bash
# The whole test suite: installs what is missing, checks the formatting, builds, runs every
# test (CTest).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
./scripts/setup.sh
./scripts/check_format.sh
./scripts/build.sh
# llvmpipe with one thread per test process: CTest already runs two processes at once.
export LP_NUM_THREADS=1
ctest --test-dir build --output-on-failure -j"${COGDDN_JOBS:-2}" -LE fuzz "$@"
