#!/usr/bin/env bash
# Plots bench/big_scenes.sh's table (whole process time and peak memory against N, for each
# reader) into docs/images/big-scenes.png:
#   bench/big_scenes_plot.sh RESULTS.txt
set -euo pipefail
results=${1:?usage: big_scenes_plot.sh RESULTS.txt}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for reader in ply yaml tachyon; do
  awk -v r="$reader" '$1 == r { print $2, $3, $4 }' "$results" > "$out/$reader.dat"
done
machine=$(sed -n '1s/^# \([^,]*\), \([0-9]*\) threads, \([0-9-]*\).*/\1, \2 threads, \3/p' "$results")
gnuplot <<GP
set terminal pngcairo size 960,420 font ",11" noenhanced
set output "docs/images/big-scenes.png"
set multiplot layout 1,2 title "spheres-N from files, 640x480, 1 sample ($machine)"
set logscale xy
set grid
set key top left
set xlabel "spheres N"
set ylabel "whole process (s)"
plot "$out/ply.dat" using 1:2 with linespoints lw 2 title "whitted, PLY", \
     "$out/yaml.dat" using 1:2 with linespoints lw 2 title "whitted, YAML", \
     "$out/tachyon.dat" using 1:2 with linespoints lw 2 title "Tachyon 0.99, .dat"
set ylabel "peak memory (MB)"
plot "$out/ply.dat" using 1:3 with linespoints lw 2 title "whitted, PLY", \
     "$out/yaml.dat" using 1:3 with linespoints lw 2 title "whitted, YAML", \
     "$out/tachyon.dat" using 1:3 with linespoints lw 2 title "Tachyon 0.99, .dat"
unset multiplot
GP
echo "wrote docs/images/big-scenes.png"
