#!/usr/bin/env bash
# Fuzzes the house loader, the model reply parser and the HTTP request handlers with
# libFuzzer (clang, AddressSanitizer + UndefinedBehaviorSanitizer) in build-fuzz/, each for
# a bounded time, through the `fuzz` CTest label. Not part of scripts/test.sh.
#   scripts/fuzz.sh [SECONDS]           fuzz each target SECONDS (default 60)
#   scripts/fuzz.sh --merge [SECONDS]   then fold the new inputs that add coverage into
#                                       fuzz/corpus/<target>/ (the default suite replays them)
# Crashes land in build-fuzz/fuzz/artifacts/; replay one with build-fuzz/fuzz/<target>_fuzz FILE.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
merge=0
if [ "${1:-}" = "--merge" ]; then merge=1; shift; fi
seconds="${1:-60}"
jobs="${COGDDN_JOBS:-1}"
targets=(house_loader reply_parser http_handlers)
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
if [ ! -f build-fuzz/build.ninja ]; then
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCOGDDN_FUZZ=ON -DCOGDDN_BUILD_BENCH=OFF \
    -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
fi
cmake -S . -B build-fuzz -DCOGDDN_FUZZ_SECONDS="$seconds" > /dev/null
ninja -C build-fuzz -j"$jobs" "${targets[@]/%/_fuzz}"
export LP_NUM_THREADS=1
export ASAN_OPTIONS="detect_leaks=1:${ASAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan_mesa.supp:${LSAN_OPTIONS:-}"
ctest --test-dir build-fuzz -L '^fuzz$' --output-on-failure
if [ "$merge" = 1 ]; then
  for t in "${targets[@]}"; do
    build-fuzz/fuzz/"${t}"_fuzz -merge=1 "fuzz/corpus/$t" "build-fuzz/fuzz/corpus/$t"
  done
fi
