#!/usr/bin/env bash
# Every test: installs missing packages, then builds and runs the Release
# suite and the unit tests under AddressSanitizer + UBSan (host-debug).
set -euo pipefail
cd "$(dirname "$0")/.."
toolchain/ensure-deps.sh
jobs="$(nproc)"

cmake --preset host-release
cmake --build --preset host-release -j "$jobs"
ctest --preset host-release -j "$jobs"

cmake --preset host-debug
cmake --build --preset host-debug -j "$jobs"
ctest --preset host-debug -j "$jobs"
