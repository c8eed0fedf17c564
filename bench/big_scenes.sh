#!/usr/bin/env bash
# Big scenes from files: whitted from a PLY sphere set and from YAML beside Tachyon on the same
# spheres-N scene (bench/spheres_scene.py writes all three from one seed), 640x480, 1 sample,
# every core. For each N and reader: the whole process's wall time and peak memory, and each
# renderer's own build (or parse) and render times, medians of REPEATS runs (docs/embree.md).
#   bench/big_scenes.sh [BUILD_DIR] [REPEATS] [N ...]    (default N: 1000 10000 100000 1000000)
# Files are kept in ${BIG_SCENES_DIR:-/tmp/whitted-big-scenes}; YAML above 10^7 spheres is skipped
# (WHITTED_BIG_YAML_MAX; 10^7 is a 1.5 GB file, read with a raised file_bytes limit), Tachyon above
# 10^6 (WHITTED_BIG_TACHYON_MAX: it needs about 19 GB at 10^7 on this layout) or when it is not
# installed.
set -euo pipefail
build=${1:-build/release}
repeats=${2:-3}
shift 2 || shift $#
counts=("$@")
[ ${#counts[@]} -gt 0 ] || counts=(1000 10000 100000 1000000)
here=$(cd "$(dirname "$0")" && pwd)
dir=${BIG_SCENES_DIR:-/tmp/whitted-big-scenes}
yaml_max=${WHITTED_BIG_YAML_MAX:-10000000}
tachyon_max=${WHITTED_BIG_TACHYON_MAX:-1000000}
render=$(cd "$build" && pwd)/examples/render/whitted-render
mkdir -p "$dir"
source "$here/median.sh"
threads=$(nproc)
echo "# $(lscpu | sed -n 's/^Model name: *//p'), $threads threads, $(date -u +%F); medians of $repeats"
echo "# reader N whole_s peak_MB build_s render_s"
measure() {  # reader N command...: prints the medians
    local reader=$1 n=$2
    shift 2
    local wall=() peak=() build=() frame=()
    for _ in $(seq "$repeats"); do
        local out
        out=$( { /usr/bin/time -f "TIME %e %M" "$@" 2>&1; } 2>&1 )
        wall+=("$(sed -n 's/^TIME \([0-9.]*\) .*/\1/p' <<<"$out")")
        peak+=("$(sed -n 's/^TIME [0-9.]* \([0-9]*\)/\1/p' <<<"$out" | awk '{ printf "%.0f", $1 / 1024 }')")
        if [ "$reader" = tachyon ]; then
            build+=("$(sed -n 's/.*Preprocessing Time: *\([0-9.]*\).*/\1/p' <<<"$out")")
            frame+=("$(sed -n 's/.*Ray Tracing Time: *\([0-9.]*\).*/\1/p' <<<"$out")")
        else
            build+=("$(sed -n 's/.*build \([0-9.]*\) ms.*/\1/p' <<<"$out" | awk '{ printf "%.3f", $1 / 1000 }')")
            frame+=("$(sed -n 's/.* in \([0-9.]*\) ms ->.*/\1/p' <<<"$out" | awk '{ printf "%.3f", $1 / 1000 }')")
        fi
    done
    echo "$reader $n $(median "${wall[@]}") $(median "${peak[@]}") $(median "${build[@]}") $(median "${frame[@]}")"
}
for n in "${counts[@]}"; do
    base=$dir/spheres-$n
    formats=ply
    [ "$n" -le "$yaml_max" ] && formats+=,yaml
    command -v tachyon >/dev/null && [ "$n" -le "$tachyon_max" ] && formats+=,dat
    for f in ${formats//,/ }; do
        want=$base.$f
        [ -e "$want" ] || python3 "$here/spheres_scene.py" "$n" "$dir" --formats "$f"
    done
    measure ply "$n" "$render" --scene "$base-ply.yaml" --threads "$threads" --spp 1 --out "$dir/out-ply.png"
    [ -e "$base.yaml" ] && [ "$n" -le "$yaml_max" ] &&
        measure yaml "$n" "$render" --scene "$base.yaml" --scene-limit file_bytes=4000000000 --threads "$threads" --spp 1 \
            --out "$dir/out-yaml.png"
    command -v tachyon >/dev/null && [ "$n" -le "$tachyon_max" ] &&
        measure tachyon "$n" tachyon "$base.dat" -numthreads "$threads" -o "$dir/out-tachyon.tga"
done
