#!/usr/bin/env bash
# Cache misses per lookup measured by a cache simulator on a fixed workload.
#
# perf stat has no hardware cache events on this machine (`perf stat -e L1-dcache-load-misses true` says
# "<not supported>", a VM), so the misses come from valgrind's cache simulation (callgrind --cache-sim=yes,
# the same simulator as cachegrind, which can collect inside one function): it simulates the host's L1 data
# cache and last-level cache and counts misses inside tt::run_workload alone, i.e. COUNT lookups of a
# footprint set after the texture and structures are built (bench/filters_bench.cpp --workload).
#
# usage: bench/cache_measure.sh BUILD_DIR [OUT.csv] [COUNT]    (default bench/results/cache/misses.csv, 4096)
# Each run builds the 1024^2 texture and its structures under the simulator first (~25 s on an idle core).
# Writes one CSV row per (filter, set, layout): D1 read misses, LL read misses and instructions per lookup.
set -euo pipefail
build=${1:?build dir}
out=${2:-bench/results/cache/misses.csv}
mkdir -p "$(dirname "$out")"
count=${3:-4096}
exe="$build/bench/filters_bench"
first=8192  # footprints 8192.. of the plane set: the middle rows of the view, where the plane recedes

runs=()
for f in trilinear ripmap sat aniso ewa; do
  for s in plane shuffled; do runs+=("$f,$s,row"); done
done
for f in trilinear ewa; do
  for s in plane shuffled; do runs+=("$f,$s,tiled"); done
done
for f in trilinear ripmap sat aniso ewa; do
  for r in 1 4 16; do runs+=("$f,ratio$r,row"); done
done

measure() {  # filter,set,layout -> csv row
  local spec=$1 tmp
  tmp=$(mktemp)
  local start=$first
  case $spec in *ratio*) start=0 ;; esac
  valgrind --tool=callgrind --cache-sim=yes --collect-atstart=no --toggle-collect='tt::run_workload*' \
    --callgrind-out-file="$tmp" "$exe" --workload="$spec,$start,$count" >/dev/null 2>&1
  # The totals line of the output file: Ir Dr Dw I1mr D1mr D1mw ILmr DLmr DLmw
  local totals
  totals=$(grep '^totals:' "$tmp" | cut -d' ' -f2-)
  rm -f "$tmp"
  read -r ir dr dw i1mr d1mr d1mw ilmr dlmr dlmw <<<"$totals"
  awk -v s="$spec" -v n="$count" -v ir="$ir" -v d1="$d1mr" -v ll="${dlmr:-0}" \
    'BEGIN { printf "%s,%.3f,%.4f,%.1f,%d\n", s, d1 / n, ll / n, ir / n, n }'
}

echo "filter,set,layout,d1_read_misses_per_lookup,ll_read_misses_per_lookup,instructions_per_lookup,lookups_simulated" >"$out"
jobs=${JOBS:-2}
printf '%s\n' "${runs[@]}" | xargs -P "$jobs" -I{} bash -c "$(declare -f measure); first=$first count=$count exe=$exe measure {}" >>"$out"
echo "wrote $out ($(($(wc -l <"$out") - 1)) rows)"
