#!/bin/sh
# Writes the 10 largest static stack frames of an image (GCC -fstack-usage
# .su files under the given object folders) to <out>. A frame is one
# function's own use, not the depth of a call chain: the run-time stack
# painting (vigil_stack_used_bytes) measures the real worst case.
#   toolchain/stack-usage.sh <out.txt> <object-dir>...
set -eu
if [ $# -lt 2 ]; then
  echo "usage: $0 <out.txt> <object-dir>..." >&2
  exit 2
fi
out=$1
shift
# .su lines: "file:line:col:function<TAB>bytes<TAB>static|dynamic[,bounded]";
# C++ names contain colons, so only the leading location is cut off.
top=$(find "$@" -name '*.su' -exec cat {} + |
  awk -F '\t' 'NF >= 3 { name = $1; sub(/^.*:[0-9]+:[0-9]+:/, "", name);
                         printf "%8d  %-16s %s\n", $2, $3, name }' |
  sort -rn | head -n 10)
printf 'largest stack frames (bytes, kind, function; image sources and vigil_hal_baremetal,\nlinked or not):\n%s\n' "$top" >"$out"
