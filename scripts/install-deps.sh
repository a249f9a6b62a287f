#!/usr/bin/env bash
# Installs the Debian 12 packages a step needs: `install-deps.sh` alone those that build and run the
# tracer, and each group named after it those of one more step:
#   tests   GoogleTest
#   bench   Google Benchmark, Python for the sweep and its venv, valgrind (bench/cache_measure.sh)
#   fuzz    clang and its sanitizer and libFuzzer runtimes (the sanitizer and fuzz builds)
#   format  clang-format (make format, make format-check)
# Idempotent: when every package is present it installs nothing and touches no package list.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libembree-dev libopenimageio-dev openimageio-tools libopenexr-dev libtbb-dev libglm-dev
  libcli11-dev nlohmann-json3-dev libvalijson-dev libtinyobjloader-dev libtinygltf-dev
  assimp-testmodels  # the models scenes/gltf-*.json and scenes/obj-spider.json render
)
for group in "$@"; do
  case "$group" in
    tests) packages+=(libgtest-dev) ;;
    bench) packages+=(libbenchmark-dev python3 python3-venv valgrind) ;;
    fuzz) packages+=(clang libclang-rt-14-dev) ;;
    format) packages+=(clang-format) ;;
    *) echo "install-deps: unknown group '$group' (expected tests, bench, fuzz or format)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo=sudo
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
