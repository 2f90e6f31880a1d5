#!/bin/sh
# Runs a Cortex-M7 image on QEMU's mps2-an500 and exits with the image's
# code (semihosting SYS_EXIT_EXTENDED); arguments after the image reach its
# main() through SYS_GET_CMDLINE.
#   toolchain/qemu-m7.sh image.elf [args...]
# -icount shift=0: virtual time counts instructions (1 ns each: a 1 GHz
# Cortex-M7 such as the i.MX RT1170 at one instruction per cycle), so
# SysTick readings and timing checks are the same on every run;
# sleep=off lets WFI jump to the next timer event instead of waiting in
# real time. The image's console text (SYS_WRITE0) arrives on stderr.
# VIGIL_QEMU_TIMEOUT_S bounds a hung image (default 300 s; timeout exits 124).
set -eu
if [ $# -lt 1 ]; then
  echo "usage: $0 image.elf [args...]" >&2
  exit 2
fi
elf=$1
shift
exec timeout "${VIGIL_QEMU_TIMEOUT_S:-300}" qemu-system-arm -M mps2-an500 -nographic \
  -monitor none -serial none -semihosting-config enable=on,target=native \
  -icount shift=0,sleep=off -kernel "$elf" -append "$*"
