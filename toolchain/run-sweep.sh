#!/usr/bin/env bash
# The T_adv sweeps of the oncoming and intersection games (and the merge
# scaling game): solution files and figures in build/sweep/.
set -euo pipefail
cd "$(dirname "$0")/.."
toolchain/ensure-deps.sh
cmake --preset host-release
cmake --build --preset host-release -j "$(nproc)" --target vigil-solve
planner/tools/run_sweep.sh build/host-release/planner/tools/vigil-solve build/sweep
