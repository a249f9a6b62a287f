#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds, tests and renders with.
# Idempotent: when every package is present it installs nothing and touches no package list.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libembree-dev libopenimageio-dev openimageio-tools libopenexr-dev libtbb-dev libglm-dev
  libgtest-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev libvalijson-dev
  libtinyobjloader-dev libtinygltf-dev assimp-testmodels
  python3 python3-venv
  clang libclang-rt-14-dev
  valgrind  # bench/cache_measure.sh: callgrind's cache simulation; its valgrind/callgrind.h is optional
)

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
