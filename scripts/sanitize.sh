#!/usr/bin/env bash
# The whole test suite (everything scripts/test.sh runs, fuzz corpora included) under
# AddressSanitizer + UndefinedBehaviorSanitizer, built with the system compiler in
# build-asan/. Slow (a second full build, sanitized tests run 2-5x slower); not part of
# scripts/test.sh. Any sanitizer report fails the test it happens in.
#   scripts/sanitize.sh                 build and run every test
#   scripts/sanitize.sh -R EvalCrash    extra arguments go to ctest
# COGDDN_JOBS sets build and test parallelism (default 1).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs="${COGDDN_JOBS:-1}"
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
if [ ! -f build-asan/build.ninja ]; then
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCOGDDN_BUILD_BENCH=OFF \
    -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined"
fi
cmake --build build-asan -j"$jobs"
export LP_NUM_THREADS=1
# Leaks are checked at exit; Mesa's JIT keeps allocations for the process (lsan_mesa.supp),
# and Mesa's GLX driver must stay loaded until then to be judged at all (keep_modules.c).
cc -shared -fPIC -o build-asan/keep_modules.so scripts/keep_modules.c
export LD_PRELOAD="$PWD/build-asan/keep_modules.so${LD_PRELOAD:+:$LD_PRELOAD}"
export ASAN_OPTIONS="detect_leaks=1:verify_asan_link_order=0:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan_mesa.supp:print_suppressions=0:${LSAN_OPTIONS:-}"
ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE fuzz "$@"
