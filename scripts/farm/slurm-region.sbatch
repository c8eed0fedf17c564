#!/usr/bin/env bash
#SBATCH --job-name=whitted-region
#SBATCH --cpus-per-task=1
# One task of a Slurm job array per region of a picture (submitted by slurm-regions.sh): task i
# renders the i-th region of regions() to OUT.region-X-Y.exr.
#
# usage: sbatch --array=0-(TILES_X*TILES_Y-1) scripts/farm/slurm-region.sbatch \
#            FARM_DIR WIDTH HEIGHT TILES_X TILES_Y OUT.exr [whitted-render flags...]
set -euo pipefail
source "$1/common.sh"
width=$2 height=$3 tiles_x=$4 tiles_y=$5 out=$6
shift 6
task=${SLURM_ARRAY_TASK_ID:?run this through sbatch --array}
region=$(regions "$width" "$height" "$tiles_x" "$tiles_y" | sed -n "$((task + 1))p")
IFS=, read -r x y _ _ <<<"$region"
exec "$whitted_render" --threads "${SLURM_CPUS_PER_TASK:-1}" --quiet --width "$width" --height "$height" "$@" \
  --region "$region" --out "${out%.exr}.region-$x-$y.exr"
