#!/bin/sh
# Runs an aarch64 Linux program built by the aarch64 preset, e.g.
#   toolchain/qemu-aarch64.sh build/aarch64/tests/planner/unit/vigil-test-lq
# binfmt is not registered on the build machines, so QEMU is called
# explicitly; -L finds the target's loader and libraries.
set -eu
exec qemu-aarch64 -L /usr/aarch64-linux-gnu "$@"
