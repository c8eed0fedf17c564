#!/usr/bin/env bash
# A triangle mesh from a file: whitted from OBJ and from PLY beside Tachyon (TRI) and POV-Ray
# (mesh2) on the same torus-N scene (bench/mesh_scene.py writes all four from one grid), 640x480,
# 1 sample, every core, the renderers taking turns REPEATS times. For each: the whole process's
# wall time and peak memory, its load (reading the file: whitted's whole time less its build,
# render and write; Tachyon's and POV-Ray's own parse times), its build (BVH) and its render,
# medians (docs/meshes.md).
#   bench/mesh_scenes.sh [BUILD_DIR] [REPEATS] [N ...]    (default N: 1000000)
# Files are kept in ${MESH_SCENES_DIR:-/tmp/whitted-mesh-scenes}; Tachyon and POV-Ray are left out
# when they are not installed (apt-get install tachyon povray).
set -euo pipefail
build=${1:-build/release}
repeats=${2:-3}
shift 2 || shift $#
counts=("$@")
[ ${#counts[@]} -gt 0 ] || counts=(1000000)
here=$(cd "$(dirname "$0")" && pwd)
dir=${MESH_SCENES_DIR:-/tmp/whitted-mesh-scenes}
render=$(cd "$build" && pwd)/examples/render/whitted-render
mkdir -p "$dir"
source "$here/median.sh"
threads=$(nproc)
echo "# $(lscpu | sed -n 's/^Model name: *//p'), $threads threads, $(date -u +%F); medians of $repeats"
echo "# renderer triangles whole_s peak_MB load_s build_s render_s"
seconds() { sed -n "s/$1/\\1/p" | head -1; }
run() {  # renderer: one run, printing "whole peak load build render"
    local out whole peak load build frame
    case $1 in
    obj | ply)
        out=$( { /usr/bin/time -f "TIME %e %M" "$render" --scene "$base-$1.yaml" --threads "$threads" --spp 1 --out "$dir/out-$1.png" 2>&1; } 2>&1 )
        build=$(seconds '.*build \([0-9.]*\) ms.*' <<<"$out" | awk '{ printf "%.3f", $1 / 1000 }')
        frame=$(seconds '.* in \([0-9.]*\) ms ->.*' <<<"$out" | awk '{ printf "%.3f", $1 / 1000 }')
        local write
        write=$(seconds '.*written in \([0-9.]*\) ms.*' <<<"$out" | awk '{ printf "%.3f", $1 / 1000 }')
        ;;
    tachyon)
        out=$( { /usr/bin/time -f "TIME %e %M" tachyon "$base.dat" -numthreads "$threads" -o "$dir/out-tachyon.tga" 2>&1; } 2>&1 )
        load=$(seconds '.*Scene Parsing Time: *\([0-9.]*\).*' <<<"$out")
        build=$(seconds '.*Preprocessing Time: *\([0-9.]*\).*' <<<"$out")
        frame=$(seconds '.*Ray Tracing Time: *\([0-9.]*\).*' <<<"$out")
        ;;
    povray)
        # POV-Ray writes only under . or /tmp (Debian's povray.conf), and needs -D (no display).
        out=$( { cd "$dir" && /usr/bin/time -f "TIME %e %M" povray "+I$base.pov" "+O$dir/out-povray.png" +W640 +H480 -A "+WT$threads" -D 2>&1; } 2>&1 )
        load=$(seconds '.*Parse Time: .*(\([0-9.]*\) seconds).*' <<<"$out")
        build=$(seconds '.*Bounding Time: .*(\([0-9.]*\) seconds).*' <<<"$out")
        frame=$(seconds '.*Trace Time: .*(\([0-9.]*\) seconds).*' <<<"$out")
        ;;
    esac
    whole=$(sed -n 's/^TIME \([0-9.]*\) .*/\1/p' <<<"$out")
    peak=$(sed -n 's/^TIME [0-9.]* \([0-9]*\)/\1/p' <<<"$out" | awk '{ printf "%.0f", $1 / 1024 }')
    if [ "$1" = obj ] || [ "$1" = ply ]; then
        load=$(awk -v w="$whole" -v b="$build" -v f="$frame" -v o="$write" 'BEGIN { printf "%.3f", w - b - f - o }')
    fi
    echo "$whole $peak ${load:-0} ${build:-0} ${frame:-0}"
}
for n in "${counts[@]}"; do
    base=$(python3 "$here/mesh_scene.py" "$n" "$dir" --formats obj,ply,pov,dat --keep)
    triangles=${base##*-}
    renderers=(obj ply)
    command -v tachyon >/dev/null && renderers+=(tachyon)
    command -v povray >/dev/null && renderers+=(povray)
    declare -A results=()
    for _ in $(seq "$repeats"); do
        for r in "${renderers[@]}"; do results[$r]+="$(run "$r")"$'\n'; done
    done
    for r in "${renderers[@]}"; do
        line="$r $triangles"
        for column in 1 2 3 4 5; do
            mapfile -t values < <(awk -v c="$column" 'NF { print $c }' <<<"${results[$r]}")
            line+=" $(median "${values[@]}")"
        done
        echo "$line"
    done
    unset results
done
