#!/usr/bin/env bash
# Builds the test suite with AddressSanitizer + UndefinedBehaviorSanitizer in build-asan (warnings as errors:
# -Wall -Wextra -Wshadow, the CI build of the strict-warning rule) and runs it;
# any report fails (halt_on_error). The largest-N stress case is left to the optimized run, and the huge-page heap
# test to glibc's allocator (ASan serves malloc itself).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPUNCHKIT_BUILD_BENCHMARKS=OFF -DPUNCHKIT_WERROR=ON \
  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer" >/dev/null
cmake --build build-asan -j"$(nproc)"
cd build-asan
ASAN_OPTIONS=detect_leaks=1:halt_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --output-on-failure -j"$(nproc)" -E 'Stress.LargestN|InstalledPackageExample|ProcessState.HugePageHeap'
