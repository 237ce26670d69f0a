#!/usr/bin/env bash
# Quick start, command 1: build, then run the main job (the paper reproduction).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >/dev/null
./build/punchkit reproduce "$@"
