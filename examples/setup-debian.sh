#!/usr/bin/env bash
# Installs the Debian packages hamr needs to build, test and plot (as root, or
# with sudo when it is available). Safe to run again.
set -euo pipefail
packages=(
  build-essential cmake
  libeigen3-dev liburdfdom-dev libtinyxml2-dev libboost-dev libboost-graph-dev
  libcgal-dev libgmp-dev libmpfr-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libyaml-cpp-dev
  libopenmpi-dev openmpi-bin
  pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest python3-matplotlib
  gnuplot-nox graphviz
  clang libclang-rt-dev
)
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${packages[@]}" >/dev/null
echo "setup-debian: ${#packages[@]} packages installed"
