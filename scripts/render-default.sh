#!/usr/bin/env bash
# `make render`: until the renderer lands, a texture demo: make a checker texture, describe it, and filter
# a receding row of footprints through every filter.
set -euo pipefail
build=${1:-build}
tracer="$build/tracer/tracer"
mkdir -p out
oiiotool --pattern checker:width=16:height=16:color1=0.9,0.9,0.9:color2=0.1,0.1,0.1 256x256 3 -d uint8 -o out/checker.png
"$tracer" texinfo out/checker.png
for f in point bilinear mip-nearest trilinear; do
  printf '%s: ' "$f"
  printf '0.5 0.5 %s 0 0 %s\n' 0.001 0.001 0.01 0.01 0.1 0.1 | "$tracer" lookup out/checker.png --filter "$f" | tr '\n' ';'
  echo
done
