#!/usr/bin/env bash
# The lane kernels compiled with -mavx2 / -mavx512f (src/sim/lane_kernel_<isa>.cpp) must emit
# no code that the linker could pick in place of a baseline function: every symbol such an
# object file defines (strong, weak or unique) must belong to its own namespace
# ehs::detail::<isa>, whose types no other file instantiates. An inline function or template of
# the baseline (a std:: helper, a header function that was not inlined) emitted there as a weak
# symbol could stand in for the baseline copy everywhere, and crash a CPU without that
# instruction set. Usage: scripts/check-lane-symbols.sh BUILD_DIR. Prints the offenders and
# exits 1 if there are any.
# `check-lane-symbols.sh --O0 SOURCE_DIR CXX` first compiles the three kernels at -O0 (what a
# Debug build does, where nothing is inlined unless forced) into a temporary folder and checks
# those objects: the kernels must not call a baseline inline function even there.
set -euo pipefail
if [ "${1:-}" = "--O0" ]; then
  src="${2:?usage: check-lane-symbols.sh --O0 SOURCE_DIR CXX}" cxx="${3:?usage: check-lane-symbols.sh --O0 SOURCE_DIR CXX}"
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  mkdir -p "$tmp/ehs.dir"
  for isa in sse2 avx2 avx512; do
    flags=(-Wno-psabi)
    [ "$isa" = avx2 ] && flags+=(-mavx2)
    [ "$isa" = avx512 ] && flags+=(-mavx512f)
    "$cxx" -O0 -std=c++20 -ffp-contract=off -fopenmp -DEHS_LANES_X86 "${flags[@]}" -I"$src/include" \
      -c "$src/src/sim/lane_kernel_${isa}.cpp" -o "$tmp/ehs.dir/lane_kernel_${isa}.cpp.o"
  done
  set -- "$tmp"
fi
build="${1:?usage: check-lane-symbols.sh BUILD_DIR}"
status=0
checked=0
for isa in sse2 avx2 avx512; do
  obj=$(find "$build" -path "*ehs.dir*" -name "lane_kernel_${isa}.cpp.o" | head -n 1)
  if [ -z "$obj" ]; then continue; fi
  checked=$((checked + 1))
  # Defined symbols with their type letter; keep code and data (not local ones: t, d, r, b).
  bad=$(nm -C --defined-only "$obj" | awk '$2 ~ /^[TWVuDRB]$/ { $1 = ""; $2 = ""; print substr($0, 3) }' |
        grep -v "^ehs::detail::${isa}::" | grep -v "ehs::detail::${isa}::Isa" |
        grep -v '^DW\.ref\.__gxx_personality_v0$' || true)  # the EH personality's data reference, not code
  if [ -n "$bad" ]; then
    echo "lane_kernel_${isa}: symbols outside ehs::detail::${isa}:"
    echo "$bad" | sed 's/^/  /'
    status=1
  fi
done
# The test is registered on x86-64 only, where the three objects must exist: finding none (a
# renamed file, a unity build) is a failure, not a pass.
if [ "$checked" != 3 ]; then
  echo "found $checked of the 3 x86-64 lane kernel objects (lane_kernel_{sse2,avx2,avx512}.cpp.o) under $build"
  status=1
fi
exit $status
