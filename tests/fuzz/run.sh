#!/usr/bin/env bash
# Builds and runs the libFuzzer targets of the file loaders.
#
#   tests/fuzz/run.sh [SECONDS_PER_TARGET]      (default 60)
#
# Configures build-fuzz/ (clang, -DHAMR_FUZZ=ON: ASan + UBSan + libFuzzer),
# builds fuzz_airframe, fuzz_mission and fuzz_campaign, and runs each for
# SECONDS_PER_TARGET on a fresh copy of the seed corpora (the repository's
# airframes, missions and campaigns, plus the kept regression inputs).
# Crashing, leaking or hanging inputs are kept in build-fuzz/artifacts/.
# Exits non-zero if any target found one. Environment: JOBS (build, default 2),
# BUILD_DIR (default <repo>/build-fuzz).
set -euo pipefail

seconds="${1:-60}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
src="$(cd "$here/../.." && pwd)"
build="${BUILD_DIR:-$src/build-fuzz}"
jobs="${JOBS:-2}"

CC=clang CXX=clang++ cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DHAMR_FUZZ=ON -DHAMR_BUILD_TESTS=OFF -DHAMR_BUILD_BENCHMARKS=OFF -DHAMR_BUILD_EXAMPLES=OFF >/dev/null
cmake --build "$build" --target fuzz_airframe fuzz_mission fuzz_campaign -j"$jobs"

mkdir -p "$build/artifacts"
status=0

# run TARGET DICT SEED_DIR_OR_FILE...
run() {
  local target="$1" dict="$2"
  shift 2
  local corpus="$build/corpus/$target"
  rm -rf "$corpus"
  mkdir -p "$corpus" "$build/artifacts/$target"
  # Seeds are copied under numbered names: equal file names from different
  # directories (tests/*/data/short_mission.yaml) must not overwrite each other.
  local s f n=0
  for s in "$@"; do
    [[ -e "$s" ]] || continue
    while IFS= read -r -d '' f; do
      cp "$f" "$corpus/seed_$((n++))_$(basename "$f")"
    done < <(find "$s" -maxdepth 1 -type f -print0)
  done
  echo "== $target: ${seconds}s, $(ls "$corpus" | wc -l) seeds"
  if ! "$build/bin/$target" "$corpus" -dict="$here/$dict" \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$build/artifacts/$target/" 2>"$build/$target.log"; then
    echo "!! $target FAILED (log: $build/$target.log, inputs: $build/artifacts/$target/)"
    grep -E "ERROR|SUMMARY|unexpected" "$build/$target.log" | head -5 || true
    status=1
  fi
  grep -E "^#[0-9]+.*(DONE|INITED)|stat::(number_of_executed_units|average_exec_per_sec)" \
    "$build/$target.log" | tail -3 || true
}

run fuzz_airframe xml.dict "$src/airframes" "$src/tests/airframe/data" "$here/regressions/fuzz_airframe"
run fuzz_mission yaml.dict "$src/examples/octorotor_reference/mission.yaml" "$src/tests/mission/data" \
  "$src/tests/campaign/data" "$here/regressions/fuzz_mission"
run fuzz_campaign yaml.dict "$src/examples/octorotor_reference/campaign.yaml" "$src/tests/campaign/data" \
  "$here/regressions/fuzz_campaign"

exit "$status"
