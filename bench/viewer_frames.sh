#!/usr/bin/env bash
# Frame time of the viewer for lab-demo at 640x480 and 1280x720 on all cores, headless
# (SDL's dummy video driver: the present step still converts to sRGB and uploads the texture).
# Run: bench/viewer_frames.sh [build/release]
set -euo pipefail
build=${1:-build/release}
for size in "640 480" "1280 720"; do
  set -- $size
  SDL_VIDEODRIVER=dummy "$build/examples/viewer/whitted-viewer" --scene lab-demo --width "$1" --height "$2" \
    --paused --time 0.35 --frames 60
done
