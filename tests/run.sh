#!/usr/bin/env bash
# Sets up a fresh Debian machine, builds hamr and runs the whole test suite:
#   bash tests/run.sh            (from anywhere)
#  1. examples/setup-debian.sh: the Debian packages (apt-get update + install);
#  2. the `release` preset (build/, GCC, Release): build everything (the test
#     programs' own sources at -O0 but for the few whose loops are the work,
#     tests/CMakeLists.txt; the product as it ships), run ctest;
#  3. the `asan` preset (build-asan/, clang -O2, AddressSanitizer +
#     UndefinedBehaviorSanitizer, libFuzzer targets): build what its suite runs
#     (not the two end-to-end programs the preset leaves out), run the same
#     ctest suite instrumented;
#  4. tests/fuzz/run.sh: the six libFuzzer targets (airframe, mission and
#     campaign loaders, mission reports, ULog reader, observations), FUZZ_SECONDS each
#     (default 45), side by side: six processes on the machine's cores for 45 s
#     of wall time, a smoke test of the loaders after the corpus replays of
#     step 3 (longer campaigns: tests/fuzz/run.sh SECONDS).
# The CPU time of each step and the whole run's time: docs/testing.md.
# Any failing step fails the script. HAMR_QUICK=1 stops after step 2.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
step() { printf '\n=== tests/run.sh: %s (%s)\n' "$1" "$(date -u +%H:%M:%S)"; }

step "Debian packages"
bash examples/setup-debian.sh

step "release build"
cmake --preset release
cmake --build --preset release -j"$jobs"
step "release tests"
ctest --preset release -j"$jobs"

if [[ "${HAMR_QUICK:-0}" == "1" ]]; then
  echo "HAMR_QUICK=1: sanitizer build and fuzzing skipped"
  exit 0
fi

step "ASan + UBSan build"
cmake --preset asan
cmake --build --preset asan -j"$jobs"
step "ASan + UBSan tests"
ctest --preset asan -j"$jobs"

step "fuzzing, ${FUZZ_SECONDS:-45} s per target"
bash tests/fuzz/run.sh "${FUZZ_SECONDS:-45}"
step "all passed"
