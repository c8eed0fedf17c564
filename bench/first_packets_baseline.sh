#!/usr/bin/env bash
# This tree's 640x480 frames (packets, both cores, realtime preset) against those of the first
# packet tracer (b1746f3: packets through render/packet_tracer.hpp, opaque scenes only — glass one
# ray at a time —, cones and CSG lane by lane; its realtime preset was the defaults), in the same
# run. That tree gets the same BM_SceneFrame (bench/first_packets_baseline.patch) and is built in
# a scratch worktree; the two binaries alternate
# REPEATS times, three repetitions each, and the medians per scene are printed with their ratio.
#   bench/first_packets_baseline.sh [BUILD_DIR] [REPEATS]
# Needs the repository's history (a full clone) and Google Benchmark.
set -euo pipefail
build=$(realpath "${1:-build/release}")
repeats=${2:-3}
here=$(cd "$(dirname "$0")/.." && pwd)
baseline=b1746f3
git -C "$here" cat-file -e "$baseline^{commit}" 2>/dev/null ||
    { echo "first_packets_baseline.sh: commit $baseline is not in this clone (it needs the history: a full clone)" >&2; exit 2; }
command -v cmake >/dev/null || { echo "first_packets_baseline.sh: cmake is not installed" >&2; exit 2; }
[ -x "$build/bench/whitted-bench" ] || { echo "first_packets_baseline.sh: no $build/bench/whitted-bench (a release build with Google Benchmark)" >&2; exit 2; }
work=$(mktemp -d)
cleanup() { git -C "$here" worktree remove --force "$work/tree" 2>/dev/null || true; rm -rf "$work"; }
trap cleanup EXIT
git -C "$here" worktree add --detach "$work/tree" "$baseline" >/dev/null
git -C "$work/tree" apply "$here/bench/first_packets_baseline.patch"
(cd "$work/tree" && cmake --preset release >/dev/null && cmake --build build/release --target whitted-bench >/dev/null)
run() {  # label binary: "label scene ms" per scene
    "$2" --benchmark_filter='BM_SceneFrame/scene:[0-4]/packets:1' --benchmark_repetitions=3 \
        --benchmark_report_aggregates_only=true --benchmark_format=csv 2>/dev/null |
        awk -F, -v who="$1" '/_median/ { gsub(/"/, "", $8); print who, $8, $3 }'
}
for _ in $(seq "$repeats"); do
    run first "$work/tree/build/release/bench/whitted-bench"
    run now "$build/bench/whitted-bench"
done > "$work/times"
echo "640x480, packets, $(nproc) threads, $repeats alternations ($(lscpu | sed -n 's/^Model name: *//p'))"
source "$here/bench/median.sh"
for scene in $(awk '{ print $2 }' "$work/times" | sort -u); do
    first=$(awk -v s="$scene" '$1 == "first" && $2 == s { print $3 }' "$work/times")
    now=$(awk -v s="$scene" '$1 == "now" && $2 == s { print $3 }' "$work/times")
    i=$(median $first) n=$(median $now)
    printf '%-10s first packets: %s -> %.1f ms   now: %s -> %.1f ms   %.2fx\n' "$scene" "$(echo $first)" "$i" "$(echo $now)" "$n" \
        "$(awk -v a="$i" -v b="$n" 'BEGIN { print a / b }')"
done
