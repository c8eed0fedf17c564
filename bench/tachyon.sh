#!/usr/bin/env bash
# whitted against Tachyon on lab-full, 640x480, both renderers on all cores, in one run:
# the two alternate REPEATS times and the medians are printed (docs/performance.md).
#   bench/tachyon.sh [BUILD_DIR] [REPEATS]
# Needs `apt-get install tachyon` and a release build with Google Benchmark.
set -euo pipefail
build=${1:-build/release}
repeats=${2:-5}
command -v tachyon >/dev/null || { echo "tachyon.sh: tachyon is not installed (apt-get install tachyon)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/bench/whitted-tachyon-scene" "$work/lab-full.dat" 0.35 640 480
threads=$(nproc)
tachyon_ms=() whitted_ms=()
for _ in $(seq "$repeats"); do
    t=$(tachyon "$work/lab-full.dat" -numthreads "$threads" -nosave 2>&1 | sed -n 's/.*Ray Tracing Time: *\([0-9.]*\).*/\1/p')
    tachyon_ms+=("$(awk -v s="$t" 'BEGIN { printf "%.1f", s * 1000 }')")
    w=$("$build/bench/whitted-bench" --benchmark_filter='BM_SceneFrame/scene:3/packets:1' --benchmark_min_time=0.5 \
        --benchmark_format=csv 2>/dev/null | awk -F, '/BM_SceneFrame/ { print $3 }')
    whitted_ms+=("$(awk -v v="$w" 'BEGIN { printf "%.1f", v }')")
done
source "$(dirname "$0")/median.sh"
tm=$(median "${tachyon_ms[@]}") wm=$(median "${whitted_ms[@]}")
echo "lab-full 640x480, $threads threads, $repeats alternations ($(lscpu | sed -n 's/^Model name: *//p'))"
echo "tachyon: ${tachyon_ms[*]} ms -> median $tm ms"
echo "whitted: ${whitted_ms[*]} ms -> median $wm ms (realtime preset, packets)"
awk -v t="$tm" -v w="$wm" 'BEGIN { printf "ratio: whitted is %.2fx faster\n", t / w }'
