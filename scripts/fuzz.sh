#!/usr/bin/env bash
# Builds the libFuzzer targets in the sanitizer build's folder (clang, ASan + UBSan, every library
# instrumented for libFuzzer: the Makefile's configure-asan), replays every kept regression input, then
# fuzzes every target at once for FUZZ_SECONDS (default 60) from its committed corpus.
# Any crash, sanitizer report, timeout or memory blow-up fails the script; the input is left in the
# build folder (crash-*, timeout-*, oom-*) to be copied into tests/fuzz/regressions/<target>/.
#   FUZZ_BUILD=build-asan FUZZ_SECONDS=60 JOBS=2 scripts/fuzz.sh [target...]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${FUZZ_BUILD:-build-asan}
seconds=${FUZZ_SECONDS:-60}
jobs=${JOBS:-$(nproc)}
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_scene fuzz_image fuzz_lookup)

[ -f "$build/CMakeCache.txt" ] || make --no-print-directory configure-asan ASAN_BUILD="$build"
cmake --build "$build" -j "$jobs" --target "${targets[@]}"

# OIIO 2.4's TextureSystem::destroy (at exit, oiio filter) trips new_delete_type_mismatch inside the library,
# and system codecs leak at exit; neither is ours to fix here (the Makefile's sanitize target does the same).
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1:new_delete_type_mismatch=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Kept inputs first, target by target; then every target fuzzes at once, each for FUZZ_SECONDS of wall
# time (libFuzzer runs one process a target: all at once keeps every core busy).
for t in "${targets[@]}"; do
  exe="$build/tests/fuzz/$t"
  # Kept inputs are replayed strictly: fuzz_image loads with a 64 MiB texture budget, so one allocation
  # above that is the loader (or a library under it) allocating from a header the budget did not see, as
  # OpenImageIO's float conversion buffer does when asked for floats (tests/fuzz/regressions/fuzz_image/
  # exr-oom-header). The fuzzing run keeps libFuzzer's own limits (2 GiB of RSS, 2 GiB in one allocation):
  # libpng, OpenEXR and other readers reserve up to that from sizes they read before failing on the
  # missing bytes, and a tighter limit would fail CI on their headers, not on this project's code.
  replay_limit=2048
  [ "$t" != fuzz_image ] || replay_limit=64
  regressions=(tests/fuzz/regressions/$t/*)
  if [ -e "${regressions[0]}" ]; then
    echo "fuzz: $t: replaying ${#regressions[@]} regression inputs"
    "$exe" -runs=1 -rss_limit_mb=2048 -malloc_limit_mb=$replay_limit "${regressions[@]}" >/dev/null 2>"$build/$t-regressions.log" ||
      { cat "$build/$t-regressions.log"; exit 1; }
  fi
done
declare -A pids
for t in "${targets[@]}"; do
  work="$build/corpus/$t"  # new inputs go here, so the committed seed corpus stays small and reviewed
  mkdir -p "$work"
  echo "fuzz: $t: ${seconds} s"
  "$build/tests/fuzz/$t" "$work" "tests/fuzz/corpus/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=65536 -artifact_prefix="$build/$t-" -print_final_stats=1 2>"$build/$t.log" &
  pids[$t]=$!
done
failed=0
for t in "${targets[@]}"; do
  if wait "${pids[$t]}"; then
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$build/$t.log" | sed "s/^/fuzz: $t: /"
  else
    tail -n 60 "$build/$t.log"
    echo "fuzz: $t failed; input kept as $build/$t-*" >&2
    failed=1
  fi
done
exit $failed
