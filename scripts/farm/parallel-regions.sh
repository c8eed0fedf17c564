#!/usr/bin/env bash
# Renders one picture in regions with GNU parallel and merges them into one EXR, equal bit for
# bit to a single-process render.
#
# usage: scripts/farm/parallel-regions.sh WIDTH HEIGHT TILES_X TILES_Y OUT.exr [whitted-render flags...]
#   JOBS=N, SSHLOGIN=...   as for parallel-frames.sh
# The regions are written beside OUT.exr as OUT.region-X-Y.exr and removed after the merge.
set -euo pipefail
farm=$(dirname "$0")
source "$farm/common.sh"
if [ $# -lt 5 ]; then
  sed -n '2,8p' "$0" >&2
  exit 2
fi
width=$1 height=$2 tiles_x=$3 tiles_y=$4 out=$5
shift 5
jobs=${JOBS:-$(nproc)}
remote=()
[ -n "${SSHLOGIN:-}" ] && remote=(--sshlogin "$SSHLOGIN")
regions "$width" "$height" "$tiles_x" "$tiles_y" |
  parallel --will-cite --jobs "$jobs" "${remote[@]}" --halt now,fail=1 --line-buffer --colsep , \
    "$whitted_render" --threads 1 --quiet --width "$width" --height "$height" "$@" \
      --region {1},{2},{3},{4} --out "${out%.exr}.region-{1}-{2}.exr"
"$farm/merge-regions.sh" "$width" "$height" "$tiles_x" "$tiles_y" "$out"
