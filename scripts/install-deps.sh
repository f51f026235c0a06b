#!/usr/bin/env bash
# Installs the Debian 12 packages seahop builds against. Idempotent: packages already present are skipped.
set -euo pipefail
pkgs=(build-essential cmake ninja-build pkg-config
      coinor-libipopt-dev libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev libceres-dev
      libgtest-dev libbenchmark-dev libboost-dev
      libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
      libopenmpi-dev openmpi-bin   # Open MPI: the cluster engine of `seahop sweep`
      librsvg2-bin                 # rsvg-convert: the figures as PNG (docs/figures.md)
      librsvg2-dev libcairo2-dev   # librsvg + cairo: --figure-format pdf|png (plot/src/export.cpp)
      python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib   # the Python module
      clang libfuzzer-14-dev)      # clang + libFuzzer: the opt-in fuzz targets (scripts/fuzz.sh)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
fi
