#!/bin/sh
# Passes only when the command's output has a line matching the pattern
# that reports "pc=0x<hex>" inside the named function of the image: from
# its address up to address + size, as `nm -S` lists them. So a fault or
# watchdog test can show the start-up code reported where the code really
# was, not just that it printed some pc.
#   pc_in_function.sh <nm> <image.elf> <function> <extended-regex> <command> [args...]
set -u
if [ $# -lt 5 ]; then
  echo "usage: $0 <nm> <image.elf> <function> <extended-regex> <command> [args...]" >&2
  exit 2
fi
nm=$1
image=$2
function=$3
pattern=$4
shift 4
symbol=$("$nm" -S "$image" | awk -v f="$function" '$4 == f && NF == 4 { print $1, $2; exit }')
if [ -z "$symbol" ]; then
  echo "pc_in_function: no function $function with a size in $image" >&2
  exit 1
fi
start=$((0x${symbol% *}))
end=$((start + 0x${symbol#* }))
output=$("$@" 2>&1)
printf '%s\n' "$output"
line=$(printf '%s\n' "$output" | grep -E -m1 -- "$pattern")
pc=$(printf '%s\n' "$line" | sed -n 's/.* pc=0x\([0-9a-f]*\).*/\1/p')
if [ -z "$pc" ]; then
  echo "pc_in_function: no line matching '$pattern' with a pc=0x..." >&2
  exit 1
fi
range=$(printf '0x%08x..0x%08x' "$start" "$end")
if [ $((0x$pc)) -lt "$start" ] || [ $((0x$pc)) -ge "$end" ]; then
  echo "pc_in_function: pc=0x$pc is outside $function [$range)" >&2
  exit 1
fi
echo "pc_in_function: pc=0x$pc is inside $function [$range)"
