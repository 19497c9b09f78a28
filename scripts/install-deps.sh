#!/usr/bin/env bash
# Installs the Debian 12 packages ehstune builds, tests and reports with (idempotent).
# `--main`: only what building ehstune and running it (with its report) needs, not the test,
# benchmark, report-check, documentation and MPI packages (the README's first command).
set -euo pipefail
pkgs=(cmake g++ make pkg-config
      libeigen3-dev nlohmann-json3-dev libnlopt-cxx-dev libnlopt-dev libceres-dev libgoogle-glog-dev
      libcli11-dev gnuplot-nox)
if [ "${1:-}" != "--main" ]; then
  pkgs+=(libgtest-dev libgmock-dev libbenchmark-dev libfuzzylite-dev
         fuzzylite                            # the CLI the FLL export is tested with
         octave octave-fuzzy-logic-toolkit    # readfis + evalfis of the .fis export (tests)
         chromium                     # scripts/check-report.sh: the report page in headless Chromium
         mkdocs                       # the documentation site: mkdocs build --strict (.ci/run)
         libopenmpi-dev openmpi-bin)  # MPI: only for the optional -DEHS_WITH_MPI=ON build and its test
fi
missing=()
for p in "${pkgs[@]}"; do dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
