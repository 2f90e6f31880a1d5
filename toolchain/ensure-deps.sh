#!/usr/bin/env bash
# Sourced by the run-* scripts: installs the Debian packages when any is
# missing, as root directly or through sudo.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
if ! "$here/install-deps.sh" --check >/dev/null 2>&1; then
  if [ "$(id -u)" -eq 0 ]; then
    "$here/install-deps.sh"
  elif command -v sudo >/dev/null; then
    sudo "$here/install-deps.sh"
  else
    echo "missing Debian packages: run toolchain/install-deps.sh as root" >&2
    exit 1
  fi
fi
