#!/usr/bin/env bash
#SBATCH --job-name=whitted-frames
#SBATCH --cpus-per-task=1
# One task of a Slurm job array per animation frame: task k renders frame k.
#
# usage: sbatch --array=A-B[:STEP] [--cpus-per-task=N] scripts/farm/slurm-frames.sbatch \
#            FARM_DIR OUT_PATTERN [whitted-render flags...]
#   FARM_DIR      this directory, absolute (Slurm runs a copy of this script elsewhere)
#   OUT_PATTERN   e.g. /shared/frames/lab-%04d.exr, on a file system every node sees
# Frames already written are skipped: resubmitting the array resumes an interrupted animation.
set -euo pipefail
source "$1/common.sh"
pattern=$2
shift 2
frame=${SLURM_ARRAY_TASK_ID:?run this through sbatch --array}
exec "$whitted_render" --threads "${SLURM_CPUS_PER_TASK:-1}" --quiet --skip-existing \
  --frame-range "$frame:$frame" --out "$pattern" "$@"
