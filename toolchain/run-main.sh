#!/usr/bin/env bash
# The main job: a software-in-the-loop run with the defaults (oncoming game,
# a distracted driver, T_adv = 2.5 s, 15 s): the firmware loop drives a
# MuJoCo car; log, summary and figures in build/sil/. Arguments are passed
# to vigil-sil (vigil-sil --help). The planner's T_adv sweeps (the paper's
# figures) are `toolchain/run-sweep.sh`.
set -euo pipefail
cd "$(dirname "$0")/.."
toolchain/ensure-deps.sh
cmake --preset host-release
cmake --build --preset host-release -j "$(nproc)" --target vigil-sil
build/host-release/sim_mujoco/sil/vigil-sil --out build/sil "$@"
