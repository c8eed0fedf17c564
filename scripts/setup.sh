#!/usr/bin/env bash
# Installs the Debian 12 packages whitted needs, only those that are missing.
# Idempotent: a second run installs nothing and makes no network request.
#   setup.sh demo   what the release build and the lab demo need (scripts/demo.sh)
#   setup.sh        that and what the whole test suite needs (scripts/test.sh)
set -euo pipefail

demo_packages=(
  g++ clang cmake ninja-build pkg-config  # clang: the release and sanitizer builds; g++: release-gcc
  catch2 libbenchmark-dev    # the release build configures its tests and benchmarks too
  libcli11-dev               # the programs' command line
  libopenexr-dev libpng-dev  # whitted::image_files (EXR and PNG)
  libopenimageio-dev         # whitted::image_io (every other format)
  libembree-dev              # whitted::embree
  libyaml-dev                # whitted::scene_file (YAML scenes)
  libsdl2-dev                # the viewer
  help2man                   # the programs' man pages, made from their --help
)
test_packages=(
  libc++-14-dev libc++abi-14-dev          # the core tests on libc++
  g++-aarch64-linux-gnu qemu-user         # the core tests for AArch64, run under emulation
  libyaml-dev:arm64          # ... which read the lab's scene files (Debian's arm64 packages)
  openimageio-tools          # idiff/iinfo, used by tests
  xvfb x11-apps imagemagick xdotool  # headless window tests
  gnuplot-nox python3-venv   # plots and the FLIP study in docs/
  parallel slurm-wlm munge   # the render-farm recipes (docs/farm.md) and their test
)
case "${1:-all}" in
  demo) packages=("${demo_packages[@]}") ;;
  all) packages=("${demo_packages[@]}" "${test_packages[@]}") ;;
  *) echo "usage: setup.sh [demo]" >&2; exit 2 ;;
esac

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "setup: installing ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
# The arm64 packages (multiarch) come from the same Debian archive.
if printf '%s\n' "${missing[@]}" | grep -q ':arm64$' && ! dpkg --print-foreign-architectures | grep -qx arm64; then
  "${sudo_cmd[@]}" dpkg --add-architecture arm64
fi
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
