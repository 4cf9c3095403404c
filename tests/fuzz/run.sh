#!/usr/bin/env bash
# Builds and runs the libFuzzer targets of the file loaders (observation
# files included), of the ULog reader and of the mission reports.
#
#   tests/fuzz/run.sh [SECONDS_PER_TARGET]      (default 45)
#   tests/fuzz/run.sh --replay BUILD_DIR TARGET
#
# Configures build-asan/ with the `asan` preset of CMakePresets.json (clang,
# -DHAMR_FUZZ=ON: ASan + UBSan + libFuzzer; the same build directory whose
# test suite tests/run.sh runs), builds fuzz_airframe, fuzz_mission,
# fuzz_campaign, fuzz_reports, fuzz_ulog and fuzz_observations, and runs the six at the same
# time, each for SECONDS_PER_TARGET of wall time, on a fresh copy of the seed
# corpora (the repository's airframes, missions and campaigns,
# tests/fuzz/seeds/, plus the kept regression inputs). Crashing, leaking or
# hanging inputs are kept in build-asan/fuzz-artifacts/. Exits non-zero if any
# target found one.
# Environment: JOBS (build, default: number of cores).
#
# --replay (the ctest fuzz_<target>.corpus of the sanitized build): runs
# BUILD_DIR/bin/TARGET once over the same seed corpus (-runs=0: every input
# executed, nothing generated) and exits non-zero on any finding.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
src="$(cd "$here/../.." && pwd)"

# The seeds of TARGET (directories: their files; or single files), the kept
# regressions included. The one list for fuzzing and for the replay.
seeds() {
  case "$1" in
    fuzz_airframe) echo "$src/airframes" "$src/tests/airframe/data" "$here/seeds/fuzz_airframe" ;;
    fuzz_mission) echo "$src/examples/octorotor_reference/mission.yaml" "$src/tests/mission/data" "$src/tests/campaign/data" \
      "$here/seeds/fuzz_mission" ;;
    fuzz_campaign) echo "$src/examples/octorotor_reference/campaign.yaml" "$src/tests/campaign/data" ;;
    fuzz_reports) echo "$here/seeds/fuzz_reports" ;;
    fuzz_ulog) echo "$here/seeds/fuzz_ulog" ;;
    fuzz_observations) echo "$here/seeds/fuzz_observations" ;;
    *) echo "tests/fuzz/run.sh: no fuzz target '$1'" >&2; return 1 ;;
  esac
  echo "$here/regressions/$1"
}

# fresh_corpus DIR SEED...: DIR emptied and filled with copies of the seeds.
fresh_corpus() {
  local corpus="$1"
  shift
  rm -rf "$corpus"
  mkdir -p "$corpus"
  # Seeds are copied under numbered names: equal file names from different
  # directories (tests/*/data/short_mission.yaml) must not overwrite each other.
  local s f n=0
  for s in "$@"; do
    [[ -e "$s" ]] || continue
    while IFS= read -r -d '' f; do
      cp "$f" "$corpus/seed_$((n++))_$(basename "$f")"
    done < <(find "$s" -maxdepth 1 -type f -print0)
  done
}

if [[ "${1:-}" == "--replay" ]]; then
  build="$2" target="$3"
  corpus="$build/fuzz-replay/$target"
  list="$(seeds "$target")"  # (an unknown target ends the script here)
  # shellcheck disable=SC2086  # the seed paths contain no spaces (repository paths)
  fresh_corpus "$corpus" $list
  exec "$build/bin/$target" "$corpus" -runs=0
fi

seconds="${1:-45}"
build="$src/build-asan"
jobs="${JOBS:-$(nproc)}"

(cd "$src" && cmake --preset asan >/dev/null)
cmake --build "$build" --target fuzz_airframe fuzz_mission fuzz_campaign fuzz_reports fuzz_ulog fuzz_observations -j"$jobs"

mkdir -p "$build/fuzz-artifacts"

# run TARGET DICT
run() {
  local target="$1" dict="$2"
  local corpus="$build/fuzz-corpus/$target" list
  mkdir -p "$build/fuzz-artifacts/$target"
  list="$(seeds "$target")"
  # shellcheck disable=SC2086  # the seed paths contain no spaces (repository paths)
  fresh_corpus "$corpus" $list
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

run fuzz_airframe xml.dict &
p1=$!
run fuzz_mission yaml.dict &
p2=$!
run fuzz_campaign yaml.dict &
p3=$!
run fuzz_reports names.dict &
p4=$!
run fuzz_ulog ulog.dict &
p5=$!
run fuzz_observations yaml.dict &
p6=$!

status=0
for t in "fuzz_airframe $p1" "fuzz_mission $p2" "fuzz_campaign $p3" "fuzz_reports $p4" "fuzz_ulog $p5" \
  "fuzz_observations $p6"; do
  set -- $t
  rc=0
  wait "$2" || rc=$?
  report "$1" "$rc"
  [[ "$rc" -eq 0 ]] || status=1
done
exit "$status"
