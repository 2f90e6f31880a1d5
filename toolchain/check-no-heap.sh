#!/bin/sh
# Fails when a linked image contains any way into a heap: the C allocator,
# newlib's reentrant allocator and sbrk behind it, or C++ operator
# new/delete. Dead code counts too: what is linked can be called.
#   toolchain/check-no-heap.sh <nm> <image.elf>
set -eu
if [ $# -ne 2 ]; then
  echo "usage: $0 <nm> <image.elf>" >&2
  exit 2
fi
nm=$1
elf=$2

# Exact C names, then the Itanium manglings of every operator new
# (_Znw/_Zna + size_t, j on 32-bit and m on 64-bit, any overload) and
# operator delete (_Zdl/_Zda + void*, any overload).
c_names='malloc|calloc|realloc|free|memalign|aligned_alloc|posix_memalign|reallocarray|_sbrk|_sbrk_r|_malloc_r|_free_r|_calloc_r|_realloc_r|_memalign_r|__wrap_malloc|__wrap_free|__wrap_calloc|__wrap_realloc'
pattern="^(${c_names})\$|^_Zn[wa][jm]|^_Zd[la]Pv"

symbols=$("$nm" "$elf") || { echo "check-no-heap: $nm failed on $elf" >&2; exit 2; }
found=$(printf '%s\n' "$symbols" | awk '{print $NF}' | grep -E "$pattern" | sort -u || true)
if [ -n "$found" ]; then
  echo "check-no-heap: $elf links heap symbols:" >&2
  printf '%s\n' "$found" | sed 's/^/  /' >&2
  exit 1
fi
echo "check-no-heap: $elf: no heap symbols"
