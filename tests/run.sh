#!/usr/bin/env bash
# Sets up a fresh Debian machine, builds hamr and runs the whole test suite.
#   bash tests/run.sh            (from the repository root)
set -euo pipefail
cd "$(dirname "$0")/.."
bash examples/setup-debian.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)"
