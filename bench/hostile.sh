#!/usr/bin/env bash
# Scene files and runs from strangers: how long whitted-render takes to answer SIGTERM in each
# phase (building Embree's BVH, tracing deep trees, encoding a big EXR or TIFF), and what a bounded render
# of the nested-glass file costs. Medians of REPEATS runs; prints one line per case.
#   bench/hostile.sh [BUILD_DIR] [REPEATS]
# Needs BIG_SCENES_DIR (default /tmp/whitted-big-scenes) to hold spheres-10000000-ply.yaml
# (bench/spheres_scene.py 10000000 DIR) for the build case; skipped otherwise.
set -euo pipefail
build=${1:-build/release}
repeats=${2:-3}
here=$(cd "$(dirname "$0")" && pwd)
render=$(cd "$build" && pwd)/examples/render/whitted-render
big=${BIG_SCENES_DIR:-/tmp/whitted-big-scenes}/spheres-10000000-ply.yaml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$here/median.sh"
echo "# $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) threads, $(date -u +%F); medians of $repeats"

# Seconds from SIGTERM, sent DELAY s after the start, to the process's exit; and its exit status.
answer() {  # DELAY command...
    local delay=$1
    shift
    "$@" >/dev/null 2>"$work/err" &
    local pid=$!
    sleep "$delay"
    local sent
    sent=$(date +%s.%N)
    kill -TERM "$pid" 2>/dev/null || true
    local status=0
    wait "$pid" || status=$?
    echo "$(echo "$(date +%s.%N) - $sent" | bc) $status"
}
case_line() {  # NAME DELAY command...
    local name=$1 delay=$2
    shift 2
    local times=() status=""
    for _ in $(seq "$repeats"); do
        read -r t s < <(answer "$delay" "$@")
        times+=("$t")
        status=$s
    done
    printf '%-44s answered SIGTERM in %.3f s (median), exit %s\n' "$name" "$(median "${times[@]}")" "$status"
}

cat >"$work/nested-glass.yaml" <<'EOF'
settings: {max_depth: 64, min_contribution: 0}
materials:
  glass: {glass: {transparency: 0.9, reflectivity: 0.1, index_of_refraction: 1.5}}
objects:
  - {material: glass, shape: {sphere: {centre: [0, 0, 1], radius: 1}}}
  - {material: glass, shape: {sphere: {centre: [0, 0, 1], radius: 0.5}}}
lights:
  - {position: [3, -3, 5]}
camera: {target: [0, 0, 1], distance: 4}
EOF

# The nested-glass file rendered whole: bounded by the ray budget.
walls=()
for _ in $(seq "$repeats"); do
    /usr/bin/time -o "$work/time" -f '%e %M' "$render" --scene "$work/nested-glass.yaml" --out "$work/glass.png" >/dev/null 2>"$work/glass.err"
    walls+=("$(cat "$work/time")")
done
printf '%-44s whole run %s s, peak %s KB (last run); %s\n' "nested glass, depth 64, no cut-off" \
    "$(median "$(for w in "${walls[@]}"; do echo "${w% *}"; done)")" "${walls[-1]#* }" "$(head -1 "$work/glass.err")"

case_line "tracing: nested glass at 3840x2160, 64 spp" 1.5 \
    "$render" --scene "$work/nested-glass.yaml" --width 3840 --height 2160 --spp 64 --out "$work/deep.exr"
case_line "encoding: 16384x16384 EXR, realtime" 6 \
    "$render" --preset realtime --width 16384 --height 16384 --max-depth 0 --no-shadows --out "$work/huge.exr"
case_line "encoding: 16384x16384 TIFF (OpenImageIO)" 30 \
    "$render" --preset realtime --width 16384 --height 16384 --max-depth 0 --no-shadows --out "$work/huge.tif"
# GIF is encoded in one call that no flag reaches: the watchdog answers.
case_line "encoding: 4096x3072 GIF (one call: the watchdog)" 3 \
    "$render" --preset realtime --width 4096 --height 3072 --out "$work/big.gif"
if [ -f "$big" ]; then
    case_line "building: 10^7 spheres behind Embree" 3 "$render" --scene "$big" --spp 1 --out "$work/big.png"
else
    echo "building: skipped ($big not found)"
fi
