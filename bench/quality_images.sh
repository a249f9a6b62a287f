#!/usr/bin/env bash
# The pictures of docs/quality.md: the checker plane at 128x128, its 128-spp reference, each filter at
# 1 spp and its error heatmap, with the PSNR/SSIM table printed as Markdown rows.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
tracer=${1:-$root/build/cli/tracer}
out="$root/docs/img/quality"
mkdir -p "$out"
scene="$root/scenes/checker-plane.json"
"$tracer" render "$scene" --reference --spp 128 --res 128x128 --aov none -o "$out/reference.exr" -o "$out/reference.png" 2>/dev/null
for f in point bilinear trilinear aniso ewa ripmap sat; do
  "$tracer" render "$scene" --filter "$f" --spp 1 --res 128x128 --aov none -o "$out/$f.exr" -o "$out/$f.png" 2>/dev/null
  "$tracer" compare "$out/$f.exr" "$out/reference.exr" --json --heatmap "$out/$f-heat.png" |
    python3 -c "import json,sys; j=json.load(sys.stdin); print(f\"| $f | {j['psnr_db']:.2f} | {j['ssim']:.4f} | {j['rmse']:.4f} |\")"
  rm -f "$out/$f.exr"
done
rm -f "$out/reference.exr"
