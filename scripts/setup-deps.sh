#!/usr/bin/env bash
# Installs every Debian 12 package snell needs to build, test and benchmark.
# This is the one place the package list lives. Safe to run repeatedly:
# it only calls apt-get when something is missing.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libvulkan-dev vulkan-validationlayers mesa-vulkan-drivers vulkan-tools
  glslang-tools glslang-dev spirv-tools
  libglm-dev libglfw3-dev
  libopenexr-dev
  libfmt-dev nlohmann-json3-dev libstb-dev libjpeg-dev libtinygltf-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libvkfft-dev libfftw3-dev
  xvfb xauth
  clang-14 libclang-rt-14-dev
  python3
  gnuplot-nox
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "setup-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
