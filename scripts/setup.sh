#!/usr/bin/env bash
# Installs the Debian 12 packages runout needs (idempotent: quick when all are present),
# then configures and builds a Release tree in build/.  Usage: bash scripts/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."
packages=(cmake g++ make libeigen3-dev libsundials-dev libgsl-dev libhdf5-dev hdf5-tools
          libgtest-dev libgmock-dev libcli11-dev libtomlplusplus-dev python3
          nlohmann-json3-dev python3-matplotlib    # runout sweep: summary.json; figure.png
          python3-h5py                             # the tutorials' figures read run.h5 and snapshots
          clang libclang-rt-14-dev xxd             # tests/fuzz: libFuzzer, its runtime; printing inputs
          clang-format-14)                         # ctest Format: the sources follow .clang-format
bash scripts/install_packages.sh "${packages[@]}"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"
