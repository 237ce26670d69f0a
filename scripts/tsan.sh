#!/usr/bin/env bash
# Builds punchkit with ThreadSanitizer in build-tsan and runs the concurrency tests: the kernel-table
# and sine-map caches hammered from several threads, and the sweep command (one case per thread).
# OMP_NUM_THREADS=1: libgomp is not instrumented, so its own synchronization would be reported; the
# threads under test are punchkit's std::threads. Any report fails the run (halt_on_error).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPUNCHKIT_BUILD_BENCHMARKS=OFF \
  -DCMAKE_CXX_FLAGS="-fsanitize=thread -fno-omit-frame-pointer" >/dev/null
cmake --build build-tsan -j"$(nproc)" --target punchkit_tests punchkit_cli punchkit_cli_tests
cd build-tsan
OMP_NUM_THREADS=1 TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
  ctest --output-on-failure -j"$(nproc)" -R 'CacheThreads|KernelTable.TablesAreShared|CliSweep|CliReliability.Sweep|CliReliability.Interrupted'
