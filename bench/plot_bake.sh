#!/usr/bin/env bash
# RMS error against bake time, from bake_bench's CSV, as a log-log PNG (gnuplot).
#   bench/plot_bake.sh [bake_bench.csv] [out.png]
set -euo pipefail
csv=${1:-bake_bench.csv}
out=${2:-${csv%.csv}.png}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# One data file per (subject, sampling): seconds, rms, K.
tail -n +2 "$csv" | while IFS=, read -r subject sampling k seconds rms mrays; do
  echo "$seconds $rms $k" >>"$tmp/$(echo "$subject-$sampling" | tr -c 'A-Za-z0-9\n-' '_').dat"
done
plots=""
for f in "$tmp"/*.dat; do
  title=$(basename "$f" .dat | tr '_' ' ')
  plots+="${plots:+, }'$f' using 1:2 with linespoints title '$title'"
done
gnuplot <<GNUPLOT
set terminal pngcairo size 900,600 noenhanced
set output '$out'
set logscale xy
set grid
set xlabel 'bake time (s)'
set ylabel 'RMS error of t'
set title 'Thickness bake: error against time, K = 4 .. 1024 rays a point'
plot $plots
GNUPLOT
echo "$out"
