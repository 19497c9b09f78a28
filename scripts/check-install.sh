#!/usr/bin/env bash
# Installs the build tree to a temporary prefix, configures and builds the downstream project
# examples/controller against it (find_package(ehstune CONFIG REQUIRED)), runs it on tuned
# results and checks its output against the installed `ehstune simulate` (the metrics JSON,
# byte for byte) and its own exact checks of the compensator (exit 1 on a mismatch).
# Usage: scripts/check-install.sh [BUILD_DIR]   (default build; it must be built already)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
for f in bin/ehstune include/ehs/fuzzy/tsk.hpp include/ehs/optimizers/problem.hpp; do
  [ -e "$prefix/$f" ] || { echo "check-install: $f not installed under $prefix" >&2; exit 1; }
done
# The libraries and the package (GNUInstallDirs may choose lib, lib64 or lib/<multiarch>).
for f in libehs.a libehs_tune.a ehstuneConfig.cmake ehstuneConfigVersion.cmake ehstuneTargets.cmake; do
  [ -n "$(find "$prefix" -name "$f" -print -quit)" ] || { echo "check-install: $f not installed under $prefix" >&2; exit 1; }
done
cmake -S examples/controller -B "$tmp/build" -DCMAKE_PREFIX_PATH="$prefix" \
      ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER} >/dev/null
cmake --build "$tmp/build" -j2 >/dev/null
for tuned in results/paper/fl_equal.cobyla.json results/paper/sm_sat_equal.cobyla.json; do
  out=$("$tmp/build/controller" "$tuned") || { echo "$out"; echo "check-install: controller failed on $tuned" >&2; exit 1; }
  want=$("$prefix/bin/ehstune" simulate "$tuned")
  got=$(printf '%s\n' "$out" | tail -n 1)
  if [ "$got" != "$want" ]; then
    echo "check-install: $tuned: the controller's closed loop differs from ehstune simulate:" >&2
    echo "  controller: $got" >&2
    echo "  ehstune:    $want" >&2
    exit 1
  fi
  n=$(printf '%s\n' "$out" | grep -c ' ok$' || true)
  [ "$n" -ge 16 ] || { echo "check-install: $tuned: only $n exact compensator checks passed" >&2; exit 1; }
  echo "check-install: $tuned: $n exact checks (compensator values, replayed MSE = stored), closed loop = ehstune simulate ($got)"
done
