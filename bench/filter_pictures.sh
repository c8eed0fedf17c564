#!/usr/bin/env bash
# Regenerates the filtering pictures of docs/materials.md: lab-demo 640x480 at 1 sample per pixel
# unfiltered, 1 sample filtered (the realtime preset) and the 64-sample unfiltered double
# reference; the floor to the horizon (a strip across the top of the floor) stacked top to
# bottom, and a crop of the near floor side by side. Needs the release build and oiiotool.
#   bench/filter_pictures.sh [OUT_DIR=docs/images]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/images}
render=build/release/examples/render/whitted-render
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
common=(--scene lab-demo --width 640 --height 480)
"$render" "${common[@]}" --preset realtime --texture-filter off --out "$work/off.png" >/dev/null
"$render" "${common[@]}" --preset realtime --texture-filter on --out "$work/on.png" >/dev/null
"$render" "${common[@]}" --preset reference --precision double --texture-filter off --out "$work/ref.png" >/dev/null
strips=() near=()
for v in off on ref; do
  oiiotool "$work/$v.png" --cut 640x200+0+40 -o "$work/h-$v.png"
  oiiotool "$work/$v.png" --cut 240x120+20+250 -o "$work/n-$v.png"
  strips+=("$work/h-$v.png") near+=("$work/n-$v.png")
done
oiiotool "${strips[@]}" --mosaic 1x3 -o "$out/filter-horizon.png"
oiiotool "${near[@]}" --mosaic 3x1 -o "$out/filter-near-floor.png"
echo "wrote $out/filter-horizon.png and $out/filter-near-floor.png"
