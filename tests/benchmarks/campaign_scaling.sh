#!/usr/bin/env bash
# Throughput and scaling of `hamr campaign` on the reference campaign
# (examples/octorotor_reference/campaign.yaml: 216 runs of the 684 s mission):
#   1 thread | 2 threads | mpirun -np 1, 1 thread | mpirun -np 2, 1 thread each
#   (mpirun's default: each rank bound to a core) | the same with --bind-to
#   none | two independent 1-thread processes at once (what the machine gives
#   to independent work: the ceiling of the other two-core rows).
# Each configuration flies the whole campaign into a fresh directory, REPEAT
# times, interleaved (so that a change of machine load hits every row alike).
# The time is hamr's own "flew 216 runs in T s" (flying only: after loading,
# until every rank is done); for the independent pair, 432 runs over the
# longer of the two. Prints the medians and the best (shortest) times as a
# Markdown table (a virtual machine's neighbours only ever add time, so the
# best of several repeats is the least disturbed figure), with the load:
# "others" is the CPU time that other processes (and the hypervisor: steal)
# took while the row ran, in cores (from /proc/stat, minus this script's own
# children), so that a noisy row can be told from a slow one.
#   bash tests/benchmarks/campaign_scaling.sh [BUILD_DIR] [REPEAT]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
repeat=${2:-5}
hamr=$build/bin/hamr
campaign=examples/octorotor_reference/campaign.yaml
[ -x "$hamr" ] || { echo "campaign_scaling: no $hamr (build the hamr target first)" >&2; exit 1; }
mpirun=$(command -v mpirun || true)
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The flying time of one `hamr campaign` (its "flew N runs in T s" line).
seconds() { sed -n 's/^flew [0-9]* runs in \([0-9.]*\) s.*/\1/p' "$1"; }

# Busy jiffies of the machine (user nice system irq softirq steal) and the CPU
# ticks of this script's finished children (cutime + cstime), both in USER_HZ.
busy() { awk '/^cpu /{print $2 + $3 + $4 + $7 + $8 + $9}' /proc/stat; }
ours() { awk '{print $16 + $17}' /proc/$$/stat; }
now() { date +%s.%N; }
start_load() { b0=$(busy); o0=$(ours); t0=$(now); }
end_load() {  # NAME: appends the cores used by others since start_load
  local b1 o1 t1
  b1=$(busy); o1=$(ours); t1=$(now)
  awk -v b="$((b1 - b0))" -v o="$((o1 - o0))" -v t="$(awk -v a="$t0" -v z="$t1" 'BEGIN {print z - a}')" \
    -v hz="$(getconf CLK_TCK)" 'BEGIN {x = (b - o) / hz / t; printf "%.2f\n", x < 0 ? 0 : x}' >>"$work/$1.others"
}

fly() {  # NAME COMMAND...: appends the flying time to $work/NAME.times
  local name=$1; shift
  rm -rf "$work/out"
  start_load
  "$@" "$campaign" -o "$work/out" >"$work/log" 2>/dev/null
  end_load "$name"
  seconds "$work/log" >>"$work/$name.times"
}

configs=(threads1 threads2)
if [ -n "$mpirun" ]; then configs+=(ranks1 ranks2 ranks2free); fi
configs+=(pair)
echo "load before: $(uptime)"
for ((k = 0; k < repeat; ++k)); do
  fly threads1 "$hamr" campaign -j 1
  fly threads2 "$hamr" campaign -j 2
  if [ -n "$mpirun" ]; then
    fly ranks1 "$mpirun" -q -np 1 "$hamr" campaign -j 1
    fly ranks2 "$mpirun" -q -np 2 "$hamr" campaign -j 1
    fly ranks2free "$mpirun" -q -np 2 --bind-to none "$hamr" campaign -j 1
  fi
  rm -rf "$work/a" "$work/b"
  start_load
  "$hamr" campaign "$campaign" -o "$work/a" -j 1 >"$work/la" 2>/dev/null &
  "$hamr" campaign "$campaign" -o "$work/b" -j 1 >"$work/lb" 2>/dev/null
  wait
  end_load pair
  printf '%s\n%s\n' "$(seconds "$work/la")" "$(seconds "$work/lb")" | sort -g | tail -1 >>"$work/pair.times"
done
echo "load after:  $(uptime)"

median() { sort -g "$1" | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
best() { sort -g "$1" | head -1; }
base=$(median "$work/threads1.times")
base_best=$(best "$work/threads1.times")
echo
echo "| configuration | cores | flying time: median (all $repeat) | best | runs/s (median) | runs/s per core | speed-up over 1 thread: median | best | others (cores) |"
echo "|---|---|---|---|---|---|---|---|---|"
for name in "${configs[@]}"; do
  t=$(median "$work/$name.times")
  tb=$(best "$work/$name.times")
  case $name in
    threads1) label="1 thread"; cores=1; runs=216 ;;
    threads2) label="2 threads"; cores=2; runs=216 ;;
    ranks1) label="mpirun -np 1, 1 thread"; cores=1; runs=216 ;;
    ranks2) label="mpirun -np 2, 1 thread each"; cores=2; runs=216 ;;
    ranks2free) label="mpirun -np 2 --bind-to none, 1 thread each"; cores=2; runs=216 ;;
    pair) label="2 independent 1-thread processes"; cores=2; runs=432 ;;
  esac
  awk -v l="$label" -v c="$cores" -v n="$runs" -v t="$t" -v tb="$tb" -v b="$base" -v bb="$base_best" \
    -v all="$(xargs <"$work/$name.times")" -v o="$(median "$work/$name.others")" -v oall="$(xargs <"$work/$name.others")" \
    'BEGIN {printf "| %s | %d | %.2f s (%s) | %.2f s | %.1f | %.1f | %.2f | %.2f | %.2f (%s) |\n", l, c, t, all, tb, n / t,
            n / t / c, (n / t) / (216 / b), (n / tb) / (216 / bb), o, oall}'
done
