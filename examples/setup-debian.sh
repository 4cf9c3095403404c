#!/usr/bin/env bash
# Installs the Debian packages hamr needs to build, test and plot (as root, or
# with sudo when it is available). Safe to run again: when every package is
# already installed (dpkg-query) it changes nothing and needs no network;
# otherwise it runs apt-get update and installs the missing ones.
set -euo pipefail
packages=(
  build-essential cmake ninja-build
  libeigen3-dev liburdfdom-dev libtinyxml2-dev libboost-dev libboost-graph-dev
  libcgal-dev libgmp-dev libmpfr-dev libbdd-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libyaml-cpp-dev
  libopenmpi-dev openmpi-bin
  pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest python3-matplotlib
  gnuplot-nox graphviz chromium-headless-shell
  clang libclang-rt-dev clang-format
)
declare -A installed=()
while read -r status name; do
  [[ "$status" == installed ]] && installed["$name"]=1
done < <(dpkg-query -W -f='${db:Status-Status} ${Package}\n' "${packages[@]}" 2>/dev/null || true)
missing=()
for p in "${packages[@]}"; do
  [[ -n "${installed[$p]:-}" ]] || missing+=("$p")
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "setup-debian: all ${#packages[@]} packages already installed"
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup-debian: ${#missing[@]} of ${#packages[@]} packages installed (${missing[*]})"
