#!/bin/sh
# usage: expect_reject.sh PATTERN COMMAND...
# Passes when COMMAND exits with code 2 and its output contains PATTERN.
pattern="$1"
shift
out="$("$@" 2>&1)"
rc=$?
printf '%s\n' "$out"
[ "$rc" -eq 2 ] || { echo "expected exit code 2, got $rc"; exit 1; }
printf '%s' "$out" | grep -qF -- "$pattern" || { echo "expected message: $pattern"; exit 1; }
