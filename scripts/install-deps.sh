#!/usr/bin/env bash
# Installs punchkit's build and test dependencies from Debian packages.
# Used by the README quick start and by .ci/run. Idempotent; needs root (or sudo).
set -euo pipefail
pkgs=(cmake g++ make pkg-config
      libfftw3-dev libeigen3-dev libgsl-dev
      libgtest-dev libgmock-dev libbenchmark-dev
      libcli11-dev nlohmann-json3-dev
      gnuplot-nox libopenblas-openmp-dev
      pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib python3-distributed)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi
