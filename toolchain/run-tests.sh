#!/usr/bin/env bash
# Every test: installs missing packages, then builds and runs the Release
# suite, the unit tests under AddressSanitizer + UBSan (host-debug), and the
# cross builds under QEMU: aarch64 Linux (qemu-aarch64) and the bare-metal
# Cortex-M7 image (qemu-system-arm), which is compared with the host run.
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

for preset in aarch64 cortex-m7; do
  cmake --preset "$preset"
  cmake --build --preset "$preset" -j "$jobs"
  ctest --preset "$preset" -j "$jobs"
done
