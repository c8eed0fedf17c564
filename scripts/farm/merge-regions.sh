#!/usr/bin/env bash
# Merges the regions of a picture, rendered to OUT.region-X-Y.exr by parallel-regions.sh or
# slurm-regions.sh, into OUT.exr: their disjoint data windows added into one image of the full
# display window (each pixel its region's value plus zeros: exact). The merged file is written
# under a temporary name and renamed; the region files are removed after it.
#
# usage: scripts/farm/merge-regions.sh WIDTH HEIGHT TILES_X TILES_Y OUT.exr
set -euo pipefail
source "$(dirname "$0")/common.sh"
if [ $# -ne 5 ]; then
  sed -n '2,7p' "$0" >&2
  exit 2
fi
width=$1 height=$2 tiles_x=$3 tiles_y=$4 out=$5
mapfile -t parts < <(region_files "${out%.exr}" "$width" "$height" "$tiles_x" "$tiles_y")
for part in "${parts[@]}"; do
  [ -f "$part" ] || { echo "merge-regions: $part is missing" >&2; exit 1; }
done
temporary="$(dirname "$out")/.$(basename "$out").merge-$$.exr"
args=("${parts[0]}")
for part in "${parts[@]:1}"; do args+=("$part" --add); done
if ! oiiotool "${args[@]}" -o "$temporary"; then
  rm -f "$temporary"
  exit 1
fi
mv -f "$temporary" "$out"
rm -f "${parts[@]}"
echo "merge-regions: merged ${#parts[@]} regions into $out"
