#!/usr/bin/env bash
# The main job: installs what is missing, builds the release preset if needed, and renders the
# lab demo. Extra arguments go to whitted-render (for example --time 0.4 --width 1280 --height 720).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
export CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}
[ -f build/release/CMakeCache.txt ] || cmake --preset release >/dev/null
cmake --build --preset release
mkdir -p out
render=build/release/examples/render/whitted-render
"$render" --scene lab-demo --out out/lab-demo.exr "$@"
"$render" --scene lab-demo --out out/lab-demo.png "$@"
echo "demo: wrote out/lab-demo.exr and out/lab-demo.png"
