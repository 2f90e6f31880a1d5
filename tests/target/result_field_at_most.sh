#!/bin/sh
# result_field_at_most.sh FIELD MAX COMMAND...
# Runs COMMAND (an image under QEMU) and checks that FIELD of its "result"
# line is a number no greater than MAX.
set -eu
field=$1 max=$2
shift 2
out=$("$@" 2>&1) || { echo "$out"; echo "result_field_at_most: the image failed"; exit 1; }
line=$(printf '%s\n' "$out" | grep '^result ' | tail -n 1)
[ -n "$line" ] || { echo "$out"; echo "result_field_at_most: no result line"; exit 1; }
echo "$line"
printf '%s\n' "$line" | awk -v f="$field" -v max="$max" '
  { for (i = 2; i <= NF; ++i) { split($i, kv, "="); if (kv[1] == f) { v = kv[2]; found = 1 } } }
  END {
    if (!found) { print "result_field_at_most: no field " f; exit 1 }
    if (v + 0 > max + 0) { print "result_field_at_most: " f " = " v " > " max; exit 1 }
    print "result_field_at_most: " f " = " v " <= " max
  }'
