#!/usr/bin/env bash
# Renders one picture in regions on a Slurm cluster: a job array of one task per region, then a
# merge job that runs once every region succeeded (afterok). Prints the merge job's id.
#
# usage: scripts/farm/slurm-regions.sh WIDTH HEIGHT TILES_X TILES_Y OUT.exr [whitted-render flags...]
#   OUT.exr       on a file system every node sees
#   SBATCH_FLAGS  extra sbatch flags for both jobs (e.g. "--partition=render --cpus-per-task=4")
#   WAIT=1        wait until the merge job ends, and fail if it failed (sbatch --wait)
set -euo pipefail
farm=$(cd "$(dirname "$0")" && pwd)
if [ $# -lt 5 ]; then
  sed -n '2,9p' "$0" >&2
  exit 2
fi
width=$1 height=$2 tiles_x=$3 tiles_y=$4 out=$5
shift 5
out=$(cd "$(dirname "$out")" && pwd)/$(basename "$out")
read -r -a flags <<<"${SBATCH_FLAGS:-}"
count=$((tiles_x * tiles_y))
logs="$(dirname "$out")/.$(basename "$out")"
array=$(sbatch --parsable "${flags[@]}" --array=0-$((count - 1)) --output="$logs.region-%a.log" \
  "$farm/slurm-region.sbatch" "$farm" "$width" "$height" "$tiles_x" "$tiles_y" "$out" "$@")
wait=()
[ "${WAIT:-0}" = 1 ] && wait=(--wait)
merge=$(sbatch --parsable "${flags[@]}" "${wait[@]}" --dependency=afterok:"$array" --kill-on-invalid-dep=yes \
  --job-name=whitted-merge --output="$logs.merge.log" \
  --wrap "'$farm/merge-regions.sh' $width $height $tiles_x $tiles_y '$out'")
echo "$merge"
