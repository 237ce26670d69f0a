#!/usr/bin/env bash
# Builds the libFuzzer target (clang, ASan + UBSan) and runs it for SECONDS (default 60) from the
# seed corpus in fuzz/corpus. Exits non-zero on any finding.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
pkgs=(clang libfuzzer-14-dev libomp-14-dev)
missing=()
for p in "${pkgs[@]}"; do dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DPUNCHKIT_BUILD_TESTS=OFF -DPUNCHKIT_BUILD_BENCHMARKS=OFF -DPUNCHKIT_BUILD_FUZZERS=ON \
  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=all" >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target cli_fuzzer
mkdir -p build-fuzz/corpus && cp fuzz/corpus/* build-fuzz/corpus/
./build-fuzz/cli_fuzzer -max_total_time="$seconds" -max_len=512 -print_final_stats=1 build-fuzz/corpus
