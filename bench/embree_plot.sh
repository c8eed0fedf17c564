#!/usr/bin/env bash
# Runs the Scene/EmbreeScene benchmark and plots frame time against N into
# docs/images/embree-crossover.png. Run from the repository root after a release build:
#   bench/embree_plot.sh [build/release [BENCH_OUTPUT]]   (BENCH_OUTPUT: reuse a saved run)
set -euo pipefail
build=${1:-build/release}
out=$(mktemp -d)
if [ -n "${2:-}" ]; then
  cp "$2" "$out/bench.txt"
else
  "$build/bench/whitted-bench-embree" --benchmark_filter='Frame' --benchmark_repetitions=3 \
    --benchmark_report_aggregates_only=true | tee "$out/bench.txt"
fi
# "BM_SpheresBruteFrame/16/real_time_median  43.7 ms ..." -> "16 43.7"
grep 'BruteFrame/.*median' "$out/bench.txt" | sed -E 's|.*Frame/([0-9]+)/real_time_median +([0-9.]+) ms.*|\1 \2|' > "$out/brute.dat"
grep 'EmbreeFrame/.*median' "$out/bench.txt" | sed -E 's|.*Frame/([0-9]+)/real_time_median +([0-9.]+) ms.*|\1 \2|' > "$out/embree.dat"
gnuplot <<GP
set terminal pngcairo size 720,440 font ",11" noenhanced
set output "docs/images/embree-crossover.png"
set logscale xy
set xlabel "spheres N (spheres:N, 640x480, primary + shadow rays, 2 cores)"
set ylabel "frame time (ms, median of 3)"
set key top left
set grid
plot "$out/brute.dat" with linespoints lw 2 title "Scene (loop over objects)", \
     "$out/embree.dat" with linespoints lw 2 title "EmbreeScene (user geometry BVH)"
GP
echo "wrote docs/images/embree-crossover.png"
