#!/usr/bin/env bash
# Cache misses per lookup measured by a cache simulator on a fixed workload, and lookups/s beside them.
#
# perf stat has no hardware cache events on this machine (`perf stat -e L1-dcache-load-misses true` says
# "<not supported>", a VM), so the misses come from valgrind's cache simulation (callgrind --cache-sim=yes,
# the cachegrind simulator, which callgrind can switch on and off from inside the program). Each row runs
# `filters_bench --workload=FILTER,SET,LAYOUT,FIRST,COUNT` (bench/filters_bench.cpp):
#   - the texture and the filter's structures are built with instrumentation off (--instr-atstart=no): a
#     few seconds under valgrind instead of ~25 s simulated;
#   - then per row the simulated caches are emptied (a 64 MiB read), a warm-up pass over the COUNT
#     footprints before FIRST is dumped apart (the cold pass: its misses include the compulsory ones) and
#     the measured pass over FIRST..FIRST+COUNT-1 is counted: the warm steady state the timed loop of
#     lookups/s runs in, without the measured lookups finding their own texels already cached.
# The simulated caches are this machine's L1 data cache and last-level cache as sysfs describes them (the
# VM's cpuid reports a 320 MiB direct-mapped L3, which valgrind would otherwise take); the simulator has
# no prefetcher, so streaming the 48-byte footprints costs 0.75 L1 misses per lookup (LL hits) on top
# of the texel misses.
#
# usage: bench/cache_measure.sh BUILD_DIR [OUT_DIR] [COUNT]   (default bench/results/cache, 4096)
# Writes OUT_DIR/misses.csv (one row per filter, set, layout) and OUT_DIR/filters_bench.json (lookups/s of
# the same rows, one thread, median of 5). Two valgrind processes at once (one per layout).
set -euo pipefail
build=${1:?build dir}
out_dir=${2:-bench/results/cache}
count=${3:-4096}
exe="$build/bench/filters_bench"
mkdir -p "$out_dir"
out="$out_dir/misses.csv"
first=8192  # footprints 8192.. of the plane set (rows 32..47 of the view); ratio sets start at 0

# valgrind simulates power-of-two set counts only: a cache whose count is not one (the Intel machine's
# 480 MiB, 16-way L3 has 491,520 sets) is simulated with the largest power of two below it (262,144 sets,
# 256 MiB), which still holds every structure here (the largest, the rip-map of the 1024^2 texture, is
# 64 MiB).
cache_arg() {  # sysfs cache index -> valgrind's SIZE,ASSOC,LINE, empty if unknown
  local d=/sys/devices/system/cpu/cpu0/cache/index$1
  [ -r "$d/size" ] || return 0
  local size ways line sets p=1
  size=$(($(sed 's/K$/*1024/; s/M$/*1048576/' "$d/size")))
  ways=$(cat "$d/ways_of_associativity") line=$(cat "$d/coherency_line_size")
  [ "$ways" -gt 0 ] && [ "$line" -gt 0 ] || return 0
  sets=$((size / (ways * line)))
  while [ $((p * 2)) -le "$sets" ]; do p=$((p * 2)); done
  echo "$((p * ways * line)),$ways,$line"
}
d1=$(cache_arg 0) ll=$(cache_arg 3)
caches=()
[ -n "$d1" ] && caches+=("--D1=$d1")
[ -n "$ll" ] && caches+=("--LL=$ll")

sets=(plane shuffled ratio1 ratio4 ratio16)
row_specs=() tiled_specs=()
for s in "${sets[@]}"; do
  for f in trilinear ripmap sat aniso ewa; do row_specs+=("$f,$s,row"); done
  for f in trilinear ripmap aniso ewa; do tiled_specs+=("$f,$s,tiled"); done  # the pyramid / rip-map readers
done

# One valgrind process per layout (the two run side by side), each building its texture and filters once,
# instrumentation off; then per row a cold and a warm dump. Prints one csv row per spec.
measure() {  # spec... -> csv rows
  local tmp args=() spec start
  tmp=$(mktemp -d)
  for spec in "$@"; do
    start=$first
    case $spec in *ratio*) start=0 ;; esac
    args+=("--workload=$spec,$start,$count")
  done
  if ! valgrind --tool=callgrind --cache-sim=yes "${caches[@]}" --instr-atstart=no --collect-atstart=no \
    --callgrind-out-file="$tmp/cg" "$exe" "${args[@]}" >"$tmp/counts" 2>"$tmp/log"; then
    cat "$tmp/log" >&2
    return 1
  fi
  # counts: "SPEC: lookups N reads/lookup R lines/lookup L"; each dump: "desc: Trigger: Client Request:
  # cold|warm SPEC" and "totals: Ir Dr Dw I1mr D1mr D1mw ILmr DLmr DLmw".
  awk '
    FNR == 1 && FILENAME != ARGV[1] { pass = ""; }
    FILENAME == ARGV[1] { sub(":", "", $1); order[++n] = $1; lookups[$1] = $3; reads[$1] = $5; lines[$1] = $7; next }
    /^desc: Trigger: Client Request:/ { pass = $5; spec = $6 }
    /^totals:/ && pass != "" { ir[pass, spec] = $2; d1[pass, spec] = $6; ll[pass, spec] = $9 }
    END {
      for (i = 1; i <= n; ++i) {
        s = order[i]; k = lookups[s]
        printf "%s,%.2f,%.3f,%.3f,%.4f,%.3f,%.4f,%.1f,%d\n", s, reads[s], lines[s], d1["warm", s] / k,
          ll["warm", s] / k, d1["cold", s] / k, ll["cold", s] / k, ir["warm", s] / k, k
      }
    }' "$tmp/counts" "$tmp"/cg.*
  rm -rf "$tmp"
}

start_time=$(date +%s)
echo "filter,set,layout,reads_per_lookup,lines_per_lookup,d1_read_misses_per_lookup,ll_read_misses_per_lookup,cold_d1_read_misses_per_lookup,cold_ll_read_misses_per_lookup,instructions_per_lookup,lookups_simulated" >"$out"
measure "${row_specs[@]}" >"$out.row" &
row_job=$!
measure "${tiled_specs[@]}" >"$out.tiled"
wait "$row_job"
cat "$out.row" "$out.tiled" >>"$out"
rm -f "$out.row" "$out.tiled"
echo "wrote $out ($(($(wc -l <"$out") - 1)) rows, $(($(date +%s) - start_time)) s, load $(cut -d' ' -f1-3 /proc/loadavg))"

# lookups/s of the same rows, one thread, in one run with the repetitions interleaved at random, so a
# change of load over the run spreads over all rows instead of favouring the first (the json holds the
# load average it started under).
start_time=$(date +%s)
"$exe" --benchmark_filter='^lookups(-tiled)?/(trilinear|ripmap|sat|aniso|ewa)/(plane|shuffled|ratio1|ratio4|ratio16)/real_time(/threads:1)?$' \
  --benchmark_repetitions=5 --benchmark_min_time=0.2 --benchmark_enable_random_interleaving=true \
  --benchmark_report_aggregates_only=true \
  --benchmark_out="$out_dir/filters_bench.json" --benchmark_out_format=json >/dev/null
echo "wrote $out_dir/filters_bench.json ($(($(date +%s) - start_time)) s)"
