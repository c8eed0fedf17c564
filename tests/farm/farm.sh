#!/usr/bin/env bash
# The render-farm recipes of docs/farm.md, end to end on this machine: frames and regions through
# GNU parallel, then through a single-node Slurm cluster that this test starts itself (munge,
# slurmctld and slurmd on localhost, in WORK_DIR). Every frame must equal a single-process render
# at time k / fps, every merged picture a single-process render, bit for bit. A part whose tools
# are missing, or whose cluster cannot start, is skipped with the reason.
# Usage: farm.sh WHITTED_RENDER IDIFF SOURCE_DIR WORK_DIR
set -uo pipefail
export WHITTED_RENDER=$1
IDIFF=$2
source "$(dirname "$0")/../lib/checks.sh"
farm=$3/scripts/farm
work=$4

rm -rf "$work"
mkdir -p "$work/ref"
cd "$work" || exit 1
frame_flags=(--preset realtime --width 160 --height 120 --fps 10)
picture=(--scene lab-glass --spp 4)
# References: frame k alone, at time k / 10; the whole picture in one process.
for k in 0 3 6; do
  "$WHITTED_RENDER" --preset realtime --width 160 --height 120 --time "0.$k" --out "ref/frame-$k.png" >/dev/null ||
    fail "reference frame $k"
done
"$WHITTED_RENDER" "${picture[@]}" --width 203 --height 150 --out ref/picture.exr >/dev/null || fail "reference picture"

check_frames() {  # check_frames LABEL PATTERN_PREFIX
  for k in 0 3 6; do
    if ! same_image "$2-0$k.png" "ref/frame-$k.png"; then fail "$1: frame $k differs from the single render"; return; fi
  done
  pass "$1: frames 0, 3, 6 equal single-process renders at k / fps"
}
check_picture() {  # check_picture LABEL FILE
  if same_image "$2" ref/picture.exr; then pass "$1: the merged regions equal the single-process picture bit for bit"
  else fail "$1: $2 differs from the single-process picture"; fi
  local left
  left=$(ls -a "$(dirname "$2")" | grep -E '\.region-[0-9]+-[0-9]+\.exr$|\.merge-' || true)
  if [ -n "$left" ]; then fail "$1: region or merge files left: $left"; fi
}

# --- GNU parallel ---------------------------------------------------------------------------
if command -v parallel >/dev/null; then
  mkdir -p parallel
  "$farm/parallel-frames.sh" 0:6:3 parallel/f-%02d.png "${frame_flags[@]}" >parallel/frames.log 2>&1 ||
    fail "parallel-frames.sh: $(tail -3 parallel/frames.log)"
  check_frames "GNU parallel" parallel/f
  JOBS=2 "$farm/parallel-regions.sh" 203 150 3 2 parallel/picture.exr "${picture[@]}" >parallel/regions.log 2>&1 ||
    fail "parallel-regions.sh: $(tail -3 parallel/regions.log)"
  check_picture "GNU parallel" parallel/picture.exr
else
  echo "SKIPPED (GNU parallel): 'parallel' is not installed (Debian: parallel)"
fi

# --- Slurm, a cluster of one node on localhost ------------------------------------------------
start_slurm() {
  local dir=$work/slurm host
  host=$(hostname -s)
  mkdir -p "$dir/state" "$dir/spool"
  chmod 700 "$dir"
  dd if=/dev/urandom of="$dir/munge.key" bs=1024 count=1 status=none && chmod 400 "$dir/munge.key"
  munged --force --socket="$dir/munge.socket" --key-file="$dir/munge.key" --pid-file="$dir/munged.pid" \
    --log-file="$dir/munged.log" --seed-file="$dir/munge.seed" || { echo "munged would not start"; return 1; }
  local port=$((20000 + $$ % 20000))
  cat >"$dir/slurm.conf" <<CONF
ClusterName=whittedfarmtest
SlurmctldHost=$host
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
AuthInfo=socket=$dir/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SchedulerParameters=sched_interval=1
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=farmtest Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$dir/slurm.conf
  slurmctld -i || { echo "slurmctld would not start: $(tail -3 "$dir/slurmctld.log" 2>/dev/null)"; return 1; }
  slurmd || { echo "slurmd would not start: $(tail -3 "$dir/slurmd.log" 2>/dev/null)"; return 1; }
  for _ in $(seq 40); do
    sinfo -h -o %t 2>/dev/null | grep -q idle && return 0
    sleep 0.5
  done
  echo "the node did not come up: $(tail -3 "$dir/slurmd.log" 2>/dev/null)"
  return 1
}
stop_slurm() {
  local dir=$work/slurm pids=()
  for pid_file in slurmd.pid slurmctld.pid munged.pid; do
    [ -f "$dir/$pid_file" ] && pids+=("$(cat "$dir/$pid_file")")
  done
  [ ${#pids[@]} -gt 0 ] || return 0
  kill "${pids[@]}" 2>/dev/null
  for _ in $(seq 50); do  # until they are gone: a next run reuses the ports
    kill -0 "${pids[@]}" 2>/dev/null || return 0
    sleep 0.1
  done
}
trap stop_slurm EXIT

missing=""
for tool in munged slurmctld slurmd sbatch sinfo; do command -v $tool >/dev/null || missing="$missing $tool"; done
if [ -n "$missing" ]; then
  echo "SKIPPED (Slurm): missing$missing (Debian: slurm-wlm, munge)"
elif ! start_slurm >slurm-start.log 2>&1; then
  echo "SKIPPED (Slurm): the local cluster could not start: $(tail -5 slurm-start.log)"
else
  mkdir -p slurm-out
  if timeout 120 sbatch --wait --array=0-6:3 --output="$work/slurm-out/.frame-%a.log" \
      "$farm/slurm-frames.sbatch" "$farm" "$work/slurm-out/f-%02d.png" "${frame_flags[@]}" >slurm-out/frames.txt 2>&1; then
    check_frames "Slurm job array" slurm-out/f
  else
    fail "slurm-frames.sbatch: $(cat slurm-out/frames.txt slurm-out/.frame-*.log 2>/dev/null | tail -5)"
  fi
  if WAIT=1 timeout 180 "$farm/slurm-regions.sh" 203 150 3 2 "$work/slurm-out/picture.exr" "${picture[@]}" \
      >slurm-out/regions.txt 2>&1; then
    check_picture "Slurm job array + merge job" slurm-out/picture.exr
  else
    fail "slurm-regions.sh: $(cat slurm-out/regions.txt slurm-out/.picture.exr.*.log 2>/dev/null | tail -5)"
  fi
fi

finish
