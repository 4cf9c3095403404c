#!/usr/bin/env bash
# Sets up a fresh Debian machine, builds the `hamr` tool and flies the
# reference mission of Salazar et al. 2020 (Section 7): fault-free Nominal, A,
# A*, B, B* and rotor-1-faulty Nominal, A, A2, A*2, B, B*; beyond the paper the
# FT case and the two scenarios again with sensors and the residual detector.
#   bash examples/octorotor_reference/run.sh [OUTPUT_DIR]     (default: out/reference)
set -euo pipefail
cd "$(dirname "$0")/../.."
out="${1:-out/reference}"
bash examples/setup-debian.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build --target hamr -j"$(nproc)"
build/bin/hamr mission examples/octorotor_reference/mission.yaml -o "$out"
echo "table: $out/table2.md, figures: $out/plots/, time series: $out/runs/"
