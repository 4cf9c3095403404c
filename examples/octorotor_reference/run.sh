#!/usr/bin/env bash
# Sets up a fresh Debian machine, builds the `hamr` tool and flies the
# reference mission of Salazar et al. 2020 (Section 7): fault-free Nominal, A,
# A*, B, B* and rotor-1-faulty Nominal, A, A2, A*2, B, B*; beyond the paper the
# FT and FT-INDI cases and the two scenarios again with sensors and the residual detector.
#   bash examples/octorotor_reference/run.sh [OUTPUT_DIR]     (default: out/reference)
# Run again, it only checks: the packages (dpkg-query, no apt-get when all are
# installed), the build (build/ is configured once, with Ninja when installed,
# and reused; cmake --build reconfigures by itself when a CMakeLists.txt
# changed), then flies the 17 runs and renders the figures on all cores.
set -euo pipefail
cd "$(dirname "$0")/../.."
out="${1:-out/reference}"
bash examples/setup-debian.sh
if ! grep -qsx 'CMAKE_BUILD_TYPE:STRING=Release' build/CMakeCache.txt; then
  generator=()
  if [[ ! -f build/CMakeCache.txt ]] && command -v ninja >/dev/null; then generator=(-G Ninja); fi
  cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release
fi
cmake --build build --target hamr -j"$(nproc)"
build/bin/hamr mission examples/octorotor_reference/mission.yaml -o "$out"
echo "report: $out/index.html, table: $out/table2.md, figures: $out/plots/, time series: $out/runs/"
