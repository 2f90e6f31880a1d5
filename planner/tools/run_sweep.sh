#!/usr/bin/env bash
# usage: run_sweep.sh VIGIL_SOLVE OUT_DIR
# Solves every game of the paper's T_adv sweeps (scenarios.md) and plots
# each sweep as one figure (Fig. 2 / Fig. 3 of the paper).
set -euo pipefail
solve="$1"
out="$2"
here="$(cd "$(dirname "$0")" && pwd)"
mkdir -p "$out"

sweep() {  # scenario d_prox t_adv...
  local scenario="$1" d_prox="$2"
  shift 2
  local files=()
  for t in "$@"; do
    local f="$out/${scenario}_tadv_${t}.json"
    "$solve" --scenario "$scenario" --t-adv "$t" --out "$f"
    files+=("$f")
  done
  /usr/bin/python3 "$here/plot_solutions.py" --d-prox "$d_prox" \
    --title "$scenario: T_adv sweep" --out "$out/$scenario.png" \
    --separation "$out/${scenario}_separation.png" "${files[@]}"
  echo "wrote $out/$scenario.png and $out/${scenario}_separation.png"
}

sweep oncoming 5 0 2.5 5
sweep intersection 6 0 0.5 1
sweep merge 4.75 0 1 2
