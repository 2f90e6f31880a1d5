#!/bin/sh
# Passes only when the command fails (with the given status, if one is
# given) AND its output names the expected reason, so a gate test cannot
# pass because of some unrelated breakage.
#   expect_failure.sh [--status N] <extended-regex> <command> [args...]
set -u
want_status=
if [ "$1" = "--status" ]; then
  want_status=$2
  shift 2
fi
pattern=$1
shift
output=$("$@" 2>&1)
status=$?
printf '%s\n' "$output"
if [ "$status" -eq 0 ]; then
  echo "expect_failure: '$*' succeeded; it should have failed" >&2
  exit 1
fi
if [ -n "$want_status" ] && [ "$status" -ne "$want_status" ]; then
  echo "expect_failure: failed with status $status, expected $want_status" >&2
  exit 1
fi
if ! printf '%s\n' "$output" | grep -Eq -- "$pattern"; then
  echo "expect_failure: failed (status $status) but output does not match '$pattern'" >&2
  exit 1
fi
echo "expect_failure: failed as expected (status $status, matched '$pattern')"
