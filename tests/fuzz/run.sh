#!/usr/bin/env bash
# Builds and runs the libFuzzer targets of the file loaders.
#
#   tests/fuzz/run.sh [SECONDS_PER_TARGET]      (default 60)
#
# Configures build-asan/ with the `asan` preset of CMakePresets.json (clang,
# -DHAMR_FUZZ=ON: ASan + UBSan + libFuzzer; the same build directory whose
# test suite tests/run.sh runs), builds fuzz_airframe, fuzz_mission and
# fuzz_campaign, and runs the three at the same time, each for
# SECONDS_PER_TARGET of wall time, on a fresh copy of the seed corpora (the
# repository's airframes, missions and campaigns, plus the kept regression
# inputs). Crashing, leaking or hanging inputs are kept in
# build-asan/fuzz-artifacts/. Exits non-zero if any target found one.
# Environment: JOBS (build, default: number of cores).
set -euo pipefail

seconds="${1:-60}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
src="$(cd "$here/../.." && pwd)"
build="$src/build-asan"
jobs="${JOBS:-$(nproc)}"

(cd "$src" && cmake --preset asan >/dev/null)
cmake --build "$build" --target fuzz_airframe fuzz_mission fuzz_campaign -j"$jobs"

mkdir -p "$build/fuzz-artifacts"

# run TARGET DICT SEED_DIR_OR_FILE...
run() {
  local target="$1" dict="$2"
  shift 2
  local corpus="$build/fuzz-corpus/$target"
  rm -rf "$corpus"
  mkdir -p "$corpus" "$build/fuzz-artifacts/$target"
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
  "$build/bin/$target" "$corpus" -dict="$here/$dict" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$build/fuzz-artifacts/$target/" 2>"$build/$target.log"
}

# report TARGET STATUS
report() {
  local target="$1" rc="$2"
  if [[ "$rc" -ne 0 ]]; then
    echo "!! $target FAILED (exit $rc; log: $build/$target.log, inputs: $build/fuzz-artifacts/$target/)"
    grep -E "ERROR|SUMMARY|unexpected" "$build/$target.log" | head -5 || true
  fi
  echo "== $target: $(grep -E "stat::number_of_executed_units" "$build/$target.log" | awk '{print $2}') runs," \
    "$(grep -E "stat::average_exec_per_sec" "$build/$target.log" | awk '{print $2}') exec/s," \
    "$(grep -oE "cov: [0-9]+" "$build/$target.log" | tail -1) edges"
}

run fuzz_airframe xml.dict "$src/airframes" "$src/tests/airframe/data" "$here/regressions/fuzz_airframe" &
p1=$!
run fuzz_mission yaml.dict "$src/examples/octorotor_reference/mission.yaml" "$src/tests/mission/data" \
  "$src/tests/campaign/data" "$here/regressions/fuzz_mission" &
p2=$!
run fuzz_campaign yaml.dict "$src/examples/octorotor_reference/campaign.yaml" "$src/tests/campaign/data" \
  "$here/regressions/fuzz_campaign" &
p3=$!

status=0
for t in "fuzz_airframe $p1" "fuzz_mission $p2" "fuzz_campaign $p3"; do
  set -- $t
  rc=0
  wait "$2" || rc=$?
  report "$1" "$rc"
  [[ "$rc" -eq 0 ]] || status=1
done
exit "$status"
