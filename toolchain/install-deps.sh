#!/usr/bin/env bash
# Installs the Debian 12 packages Vigil builds, tests and plots with.
# Idempotent: packages already present are skipped by apt; run as root.
set -euo pipefail

packages=(
  build-essential cmake ninja-build git
  libeigen3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev
  python3-matplotlib python3-numpy
  # cross targets (issue 3): aarch64 Linux and bare-metal Cortex-M7, run under QEMU
  crossbuild-essential-arm64
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib
  qemu-user qemu-system-arm
  # software in the loop (issue 4): MuJoCo (its CMake package needs qhull)
  libmujoco-dev libqhull-dev
  # telemetry link (issue 5): Cyclone DDS 0.10 (libddsc, libcycloneddsidl) and idlc
  cyclonedds-dev cyclonedds-tools
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# --check: only report whether everything is present (exit 1 if not).
if [ "${1:-}" = "--check" ]; then
  [ ${#missing[@]} -eq 0 ] && exit 0
  echo "missing: ${missing[*]}"
  exit 1
fi

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps.sh: all ${#packages[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps.sh: run as root (apt-get needs it)" >&2
  exit 1
fi

echo "install-deps.sh: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
