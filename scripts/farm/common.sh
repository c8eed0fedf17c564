# Shared by the farm scripts: where whitted-render is, and the regions of a picture.
# shellcheck shell=bash
whitted_render=${WHITTED_RENDER:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/build/release/examples/render/whitted-render}
if [ ! -x "$whitted_render" ]; then
  echo "farm: no whitted-render at $whitted_render (build it, or set WHITTED_RENDER)" >&2
  exit 2
fi

# regions W H TX TY: one "X,Y,W,H" per line, a TX x TY grid covering the W x H picture (the last
# column and row take the remainder).
regions() {
  local width=$1 height=$2 tiles_x=$3 tiles_y=$4 i j x y w h
  for ((j = 0; j < tiles_y; j++)); do
    for ((i = 0; i < tiles_x; i++)); do
      x=$((i * width / tiles_x)); w=$(((i + 1) * width / tiles_x - x))
      y=$((j * height / tiles_y)); h=$(((j + 1) * height / tiles_y - y))
      echo "$x,$y,$w,$h"
    done
  done
}

# region_files STEM W H TX TY: the file each region is rendered to, in the order of regions().
region_files() {
  local stem=$1
  shift
  regions "$@" | awk -F, -v s="$stem" '{ print s ".region-" $1 "-" $2 ".exr" }'
}
