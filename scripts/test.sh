#!/usr/bin/env bash
# Quick start, command 2: build, then run the whole test suite with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >/dev/null
cd build && ctest --output-on-failure -j"$(nproc)"
