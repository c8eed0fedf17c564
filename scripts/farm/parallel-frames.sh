#!/usr/bin/env bash
# Renders an animation's frames with GNU parallel: one whitted-render per frame, on this
# machine's cores or on other hosts (--sshlogin, which needs whitted-render at the same path
# there and a shared file system for the frames).
#
# usage: scripts/farm/parallel-frames.sh A:B[:STEP] OUT_PATTERN [whitted-render flags...]
#   OUT_PATTERN    e.g. frames/lab-%04d.exr (frame numbers, as --frame-range takes them)
#   JOBS=N         renders at a time (default: one per core, each with --threads 1)
#   SSHLOGIN=...   GNU parallel's --sshlogin list, e.g. "2/node1,2/node2,:" (":" is this host)
# Frames already written are skipped, so an interrupted run resumes where it stopped.
set -euo pipefail
source "$(dirname "$0")/common.sh"
if [ $# -lt 2 ]; then
  sed -n '2,12p' "$0" >&2
  exit 2
fi
range=$1
pattern=$2
shift 2
IFS=: read -r first last step <<<"$range"
step=${step:-1}
jobs=${JOBS:-$(nproc)}
remote=()
[ -n "${SSHLOGIN:-}" ] && remote=(--sshlogin "$SSHLOGIN")
# Each job renders the one-frame range k:k, so frame k is at time k / fps as in a single process.
seq "$first" "$step" "$last" |
  parallel --will-cite --jobs "$jobs" "${remote[@]}" --halt now,fail=1 --line-buffer \
    "$whitted_render" --threads 1 --quiet --skip-existing --frame-range {}:{} --out "$pattern" "$@"
