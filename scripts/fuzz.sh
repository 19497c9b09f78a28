#!/usr/bin/env bash
# Builds the libFuzzer config-loader target (fuzz/config_fuzz.cpp) with clang and runs it for a
# bounded time. Usage: scripts/fuzz.sh [SECONDS=60]. Exits non-zero on any finding (crash,
# sanitizer report, unexpected exception). Crash inputs are written to build-fuzz/findings/.
set -euo pipefail
cd "$(dirname "$0")/.."
secs="${1:-60}"
jobs="${EHS_FUZZ_JOBS:-2}"

# clang++ with the libFuzzer/sanitizer runtimes (Debian 12: clang-14, libclang-rt-14-dev;
# libomp-14-dev because the top-level CMakeLists finds OpenMP with whatever compiler it is given).
need=()
command -v clang++-14 >/dev/null 2>&1 || need+=(clang-14)
for p in libclang-rt-14-dev libomp-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}"
fi
CXX_BIN="$(command -v clang++-14)"

cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER="$CXX_BIN" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DEHS_BUILD_FUZZ=ON -DEHS_BUILD_TESTS=OFF -DEHS_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz --target config_fuzz -j"$jobs"

# Seed corpus: every bundled config, plus the bad-config set (their error paths), copied so
# that libFuzzer never writes into the source tree. New inputs go to build-fuzz/corpus.
seeds=build-fuzz/seeds corpus=build-fuzz/corpus findings=build-fuzz/findings
rm -rf "$seeds"; mkdir -p "$seeds" "$corpus" "$findings"
find configs tests/data/bad -type f -print0 | while IFS= read -r -d '' f; do cp "$f" "$seeds/$(echo "$f" | tr '/' '_')"; done

# JSON tokens, the config's key names, and hostile tokens: nesting (the depth limit is 64),
# duplicate keys, NUL, hex, out-of-range seeds, overflowing frequencies, explicit nulls.
dict=build-fuzz/json.dict
cat >"$dict" <<'DICT'
"{"
"}"
"["
"]"
":"
","
"null"
"true"
"false"
"1e999"
"-0"
"1e-320"
"\"controller\""
"\"type\""
"\"fl\""
"\"sm\""
"\"plant\""
"\"fuzzy\""
"\"reference\""
"\"rules\""
"\"grid\""
"\"paired\""
"\"centers_e\""
"\"centers_de\""
"\"outputs\""
"\"simulation\""
"\"dt\""
"\"horizon_s\""
"\"t_start\""
"\"supply_fluctuation\""
"\"random\""
"\"hold_s\""
"\"tuning\""
"\"free\""
"\"bounds\""
"\"gains\""
"\"config\""
"\"tool\""
"\"scenarios\""
"\"train\""
"\"validation\""
"\"list\""
"\"sample\""
"\"count\""
"\"ranges\""
"\"plant.kv\""
"\"plant.supply_fluctuation.seed\""
"\"\xc2\xb15%\""
"\"include_nominal\""
"\"aggregate\""
"\"_comment\""
"[[[[[[[[[[[[[[[["
"]]]]]]]]]]]]]]]]"
"{\"a\":{\"a\":{\"a\":{\"a\":"
"}}}}"
"\"plant\":{},\"plant\":{}"
"\"Mt\":1,\"Mt\":2"
"\"_comment\":1,\"_comment\":2"
"\"type\":\"fl\",\"type\":\"sm\""
"\x00"
"0x10"
"\"seed\":-1"
"\"seed\":4294967296"
"\"frequency_hz\":1e308"
"\"Mt\":null"
DICT

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
echo "fuzz.sh: running config_fuzz for ${secs} s"
set +e
./build-fuzz/fuzz/config_fuzz -max_total_time="$secs" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
  -dict="$dict" -artifact_prefix="$findings/" -print_final_stats=1 "$corpus" "$seeds" 2>build-fuzz/fuzz.log
rc=$?
set -e
tail -n 20 build-fuzz/fuzz.log
if [ "$rc" -ne 0 ]; then
  echo "fuzz.sh: FINDING (exit $rc): see build-fuzz/fuzz.log and $findings/" >&2
  ls -l "$findings" >&2 || true
  exit 1
fi
echo "fuzz.sh: no findings in ${secs} s"
