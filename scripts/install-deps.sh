#!/usr/bin/env bash
# Installs the Debian 12 packages ehstune builds, tests and reports with (idempotent).
set -euo pipefail
pkgs=(cmake g++ make pkg-config
      libeigen3-dev nlohmann-json3-dev libnlopt-cxx-dev libnlopt-dev libceres-dev libgoogle-glog-dev
      libgtest-dev libgmock-dev libcli11-dev libbenchmark-dev
      gnuplot-nox libfuzzylite-dev fuzzylite     # fuzzylite: the CLI the FLL export is tested with
      octave octave-fuzzy-logic-toolkit          # readfis + evalfis of the .fis export (tests)
      libopenmpi-dev openmpi-bin)  # MPI: only for the optional -DEHS_WITH_MPI=ON build and its test
missing=()
for p in "${pkgs[@]}"; do dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
