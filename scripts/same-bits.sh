#!/usr/bin/env bash
# Two builds of `tracer` held to the same bits: every shipped scene rendered small through every filter
# (and tiled and half-float levels, srgb8 levels, the Gaussian pixel with its own EWA kernel, ray cones,
# one ray at a time, the reference), and lookups through every filter under every wrap mode, each output
# compared byte for byte. For refactors that must change no result:
#   scripts/same-bits.sh OLD_TRACER NEW_TRACER [OUT_DIR]
# Exits 1 when any output differs (or one build fails where the other does not), naming each.
set -uo pipefail
[ $# -ge 2 ] || { echo "usage: $0 OLD_TRACER NEW_TRACER [OUT_DIR]" >&2; exit 2; }
old=$1 new=$2 out=${3:-out/same-bits}
cd "$(dirname "$0")/.."
mkdir -p "$out/old" "$out/new"
compared=0 differ=0

both() {  # name, then the tracer arguments; -o is added
  local name=$1
  shift
  "$old" "$@" -o "$out/old/$name.exr" >/dev/null 2>"$out/old/$name.err"
  local rc_old=$?
  "$new" "$@" -o "$out/new/$name.exr" >/dev/null 2>"$out/new/$name.err"
  local rc_new=$?
  compared=$((compared + 1))
  if [ $rc_old != $rc_new ]; then
    echo "differ: $name (exit $rc_old against $rc_new)"
    differ=$((differ + 1))
  elif [ $rc_old = 0 ] && ! cmp -s "$out/old/$name.exr" "$out/new/$name.exr"; then
    echo "differ: $name"
    differ=$((differ + 1))
  fi
}

for scene in scenes/*.json; do
  s=$(basename "$scene" .json)
  small=(--res 64x48 --spp 2)
  for f in point bilinear mip-nearest trilinear aniso ewa ripmap sat sat-tent oiio-trilinear; do
    both "$s-$f" render "$scene" --filter $f "${small[@]}"
  done
  both "$s-aniso-tiled-half" render "$scene" --filter aniso "${small[@]}" --texel-layout tiled --texel-format half
  both "$s-trilinear-srgb8" render "$scene" --filter trilinear "${small[@]}" --texel-format srgb8
  both "$s-ewa-gaussian" render "$scene" --filter ewa "${small[@]}" --pixel-filter gaussian --ewa-alpha 3
  both "$s-cones" render "$scene" --filter aniso "${small[@]}" --footprint cones-aniso
  both "$s-one-ray" render "$scene" --filter trilinear --res 64x48 --spp 1 --no-packets
  both "$s-reference" render "$scene" --reference --no-cache --res 48x32 --spp 8
done

# Lookups: a noise texture, footprints from tiny to wider than the texture, any orientation and
# anisotropy, uv inside and outside [0, 1).
oiiotool --pattern noise:type=uniform:min=0:max=1 128x96 4 -d uint8 -o "$out/noise.png"
awk 'BEGIN {
  srand(7)
  for (i = 0; i < 300; ++i) {
    u = -1.5 + 4 * rand(); v = -1.5 + 4 * rand()
    s = 10 ^ (-4 + 3.7 * rand()); a = 6.283185 * rand(); r = 10 ^ (1.5 * rand())
    printf "%.17g %.17g %.17g %.17g %.17g %.17g\n", u, v, s * cos(a), s * sin(a), -s / r * sin(a), s / r * cos(a)
  }
}' >"$out/footprints.txt"
for f in point bilinear mip-nearest trilinear aniso ewa ripmap sat sat-tent reference oiio-trilinear oiio-aniso; do
  for w in repeat clamp mirror black; do
    "$old" lookup "$out/noise.png" --filter $f --wrap $w --json <"$out/footprints.txt" >"$out/old/lookup-$f-$w.txt" 2>&1
    "$new" lookup "$out/noise.png" --filter $f --wrap $w --json <"$out/footprints.txt" >"$out/new/lookup-$f-$w.txt" 2>&1
    compared=$((compared + 1))
    cmp -s "$out/old/lookup-$f-$w.txt" "$out/new/lookup-$f-$w.txt" || { echo "differ: lookup $f $w"; differ=$((differ + 1)); }
  done
done
echo "same-bits: $compared outputs compared, $differ differ"
[ $differ = 0 ]
