#!/usr/bin/env bash
# Every test: installs missing packages, then builds and runs the Release
# suite, the unit tests under AddressSanitizer + UBSan (host-debug), and the
# cross builds under QEMU: aarch64 Linux (qemu-aarch64) and the bare-metal
# Cortex-M7 image (qemu-system-arm), which is compared with the host run.
# Each stage prints how long it took, so a slow CI run shows where.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"

timed() {
  local start=$SECONDS
  "$@"
  echo "run-tests: '$*' took $((SECONDS - start)) s (total $SECONDS s)"
}

timed toolchain/ensure-deps.sh
for preset in host-release host-debug aarch64 cortex-m7; do
  timed cmake --preset "$preset"
  timed cmake --build --preset "$preset" -j "$jobs"
  timed ctest --preset "$preset" -j "$jobs"
done
