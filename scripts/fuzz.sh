#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and runs them for SECONDS in all (default 60):
# two thirds on the command line (seed corpus fuzz/corpus, inputs up to 512 bytes), one third on the
# JSON case files (fuzz/config_corpus, inputs up to 1.1 MB: above the size limit, deep nesting).
# Exits non-zero on any finding.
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
cmake --build build-fuzz -j"$(nproc)" --target cli_fuzzer config_fuzzer
mkdir -p build-fuzz/corpus build-fuzz/config_corpus
cp fuzz/corpus/* build-fuzz/corpus/ && cp fuzz/config_corpus/* build-fuzz/config_corpus/
./build-fuzz/cli_fuzzer -max_total_time="$((seconds * 2 / 3))" -max_len=512 -print_final_stats=1 build-fuzz/corpus
./build-fuzz/config_fuzzer -max_total_time="$((seconds / 3))" -max_len=1100000 -rss_limit_mb=4096 -print_final_stats=1 \
  build-fuzz/config_corpus
