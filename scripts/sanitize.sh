#!/usr/bin/env bash
# Builds the test suite with AddressSanitizer + UndefinedBehaviorSanitizer (EHS_SANITIZE=ON) in
# build-asan and runs it with ctest. Usage: scripts/sanitize.sh [extra ctest args...].
# Exits non-zero on any failure or sanitizer report (UBSan is built with
# -fno-sanitize-recover=undefined, so a report aborts the test that triggers it).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${EHS_SANITIZE_JOBS:-2}"

# RelWithDebInfo at -O1 -g1: ASan's recommended optimisation level and line tables for the
# reports, about a third less compile time than the default -O2 -g. Floating-point results do
# not depend on the level (-ffp-contract=off, no -ffast-math, SSE2 doubles).
# Ninja when available (it overlaps the single-file targets that Make runs one at a time); an
# existing build dir keeps the generator it was configured with.
gen=()
if [ ! -f build-asan/CMakeCache.txt ] && command -v ninja >/dev/null 2>&1; then gen=(-G Ninja); fi
# A unity build of the libraries (the default since CMakeLists.txt made it one; CMake merges up
# to 8 sources of a target into one translation unit, so the heavy headers, Ceres and
# nlohmann/json, are parsed once per 8 files); the test files are compiled one by one
# (tests/CMakeLists.txt).
cmake -S . -B build-asan "${gen[@]}" -DEHS_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEHS_BUILD_BENCH=OFF -DCMAKE_UNITY_BUILD=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" >/dev/null
cmake --build build-asan -j"$jobs"

# What works with the OpenMP runtime (libgomp, not instrumented): the defaults. The suite,
# including the multi-threaded evaluator/tuner tests, passes with leak detection on and without
# suppressions. abort_on_error turns a report into a crash that ctest cannot miss; the extra
# checks (stack use after return, init order) cost little here.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# Longest tests first: ctest orders a parallel run by the durations of earlier runs
# (Testing/Temporary/CTestCostData.txt), which a fresh build dir lacks, and then runs the tests
# in file order, so the one-minute lane tests near the end of the list ran last, one per core,
# for a minute of tail. The plain build's last ctest run (build/, which .ci/run runs first) has
# the same ordering of long and short tests, so its cost file seeds this one; a test it lacks
# counts as cost 0 and runs last. EHS_COST_SOURCE names another build dir.
cost_src="${EHS_COST_SOURCE:-build}/Testing/Temporary/CTestCostData.txt"
mkdir -p build-asan/Testing/Temporary
if [ ! -f build-asan/Testing/Temporary/CTestCostData.txt ] && [ -f "$cost_src" ]; then
  cp "$cost_src" build-asan/Testing/Temporary/CTestCostData.txt
fi
# OctaveFis runs an external program (Octave) for ~2 CPU minutes; the sanitizers add nothing there.
# The three statistical identification tests repeat fits the other Identify tests already run
# under the sanitizers (190 s, 43 s and about 125 s here, instead of 8 s, 2 s and 12 s); the
# fitted-plant round trip (22 s under ASan) runs identify and tune as processes whose code the
# other tests cover. The two longest thread-count tests (the Ceres continuation's, 46 s, and
# identify's, 41 s under ASan) repeat at 1 and 2 threads solves that the other Tune and Identify
# tests run under the sanitizers at 2 threads; their point, identical numbers for any thread count,
# is checked by the plain suite.
ctest --test-dir build-asan --output-on-failure -j"$jobs" \
  -E '^(OctaveFis[.]|Identify[.](StandardErrorsShrinkWithMoreData|EstimatesAreWithinThreeStandardErrorsOfTheTruth|RecoversTheTruthFromFarStarts|ResultIsBitIdenticalForAnyThreadCount)|IdentifyCli[.]TraceInFittedConfigOutThenTuneAndCheckOnTheTruePlant|Tune[.]CeresContinuationIsThreadCountInvariant)' "$@"
