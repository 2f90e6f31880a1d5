#!/bin/sh
# compare_with_host.sh REFERENCE TOLERANCE COMMAND...
# Runs COMMAND (an image under QEMU) and compares its "result" line with
# the host build's, saved in REFERENCE: mode and counters must be equal,
# positions, speed and minimum separation within TOLERANCE (m, m/s).
set -eu
ref=$1 tol=$2
shift 2
if [ ! -f "$ref" ]; then
  echo "compare_with_host: no host reference '$ref': run the host-release tests first" >&2
  exit 1
fi
out=$("$@" 2>&1) || { echo "$out"; echo "compare_with_host: the image failed"; exit 1; }
echo "$out"
host=$(grep '^result ' "$ref" | tail -n 1)
target=$(printf '%s\n' "$out" | grep '^result ' | tail -n 1)
[ -n "$target" ] || { echo "compare_with_host: the image printed no result line"; exit 1; }
echo "host:   $host"
echo "target: $target"
printf '%s\n%s\n' "$host" "$target" | awk -v tol="$tol" '
  { for (i = 2; i <= NF; ++i) { split($i, kv, "="); v[NR, kv[1]] = kv[2]; keys[kv[1]] = 1 } }
  END {
    bad = 0
    for (k in keys) {
      if (k == "solve_us_max" || k ~ /^command_late/) continue  # timing differs by target
      a = v[1, k]; b = v[2, k]
      if (k ~ /^(min_separation_m|ego_x|ego_y|ego_v)$/) {
        d = a - b; if (d < 0) d = -d
        if (d > tol) { print "differs: " k " host " a " target " b; bad = 1 }
      } else if (a != b) { print "differs: " k " host " a " target " b; bad = 1 }
    }
    exit bad
  }'
echo "compare_with_host: same run within $tol"
