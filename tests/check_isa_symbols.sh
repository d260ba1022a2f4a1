#!/usr/bin/env bash
# Usage: check_isa_symbols.sh ISA OBJECT...   (ISA: avx2 or avx512)
# Fails when the object of an instruction set's build defines a shared (weak or global) symbol that is not code
# of that instruction set: the linker keeps one copy of such a symbol for the whole program, and that copy
# would run on CPUs without the instruction set.
set -euo pipefail
isa="$1"
shift
case "$isa" in
  avx2) own=(-e 'xsimd::avx2' -e 'pfdrive_avx2_' -e 'avx2LaneKernels') ;;
  avx512) own=(-e 'xsimd::avx512' -e 'pfdrive_avx512_' -e 'avx512LaneKernels') ;;
  *) echo "unknown instruction set '$isa'" >&2; exit 2 ;;
esac
foreign=$(nm -C --defined-only "$@" | awk '$2 ~ /^[TWVu]$/ { $1 = ""; $2 = ""; print }' |
  grep -v "${own[@]}" -e 'DW.ref.__gxx_personality_v0' || true)
if [[ -n "$foreign" ]]; then
  echo "shared symbols of no instruction set in the $isa build:"
  echo "$foreign"
  exit 1
fi
echo "the $isa build defines only $isa code"
