#!/usr/bin/env bash
# Fails when the AVX2 object defines a shared (weak or global) symbol that is not AVX2 code of its own: the
# linker keeps one copy of such a symbol for the whole program, and an AVX2 copy would run on CPUs without AVX2.
set -euo pipefail
foreign=$(nm -C --defined-only "$@" | awk '$2 ~ /^[TWVu]$/ { $1 = ""; $2 = ""; print }' |
  grep -v -e 'xsimd::avx2' -e 'pfdrive_avx2_' -e 'avx2LaneKernels' -e 'DW.ref.__gxx_personality_v0' || true)
if [[ -n "$foreign" ]]; then
  echo "shared symbols of no instruction set in the AVX2 build:"
  echo "$foreign"
  exit 1
fi
echo "the AVX2 build defines only AVX2 code"
