#!/usr/bin/env bash
# `make render`: renders the default scene into out/default.exr (colour and every AOV, linear) and
# out/default.png (sRGB), in one render.
set -euo pipefail
build=${1:-build}
"$build/cli/tracer" render scenes/default.json -o out/default.exr -o out/default.png
