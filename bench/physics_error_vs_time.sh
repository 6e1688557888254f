#!/usr/bin/env bash
# The plane of error against time, against the physics (issue 25; docs/quality.md, presets.md):
# on the fit's held-out views (the bunny and the knot under lights no fit saw), each medium's
# preset at lucent's quality settings and Cycles at 1, 4, 16, 64 and 256 samples a pixel, every
# point its relative RMSE against the 512-sample reference and its seconds
# (bench/physics_error_bench.cpp says how each is measured). Writes, in bench/results/:
#   physics_error_vs_time.csv  a row a point and view;
#   physics_error_vs_time.txt  the means over the views, and the speed-up at equal error;
#   physics_error_vs_time.png  the plot of the means.
# The Cycles renders go to build/physics-series (kept: a rerun renders only what is missing).
# Installs Blender, numpy and gnuplot from Debian when they are missing (the benchmark's own
# set-up). Run after a build with the bench on (./scripts/build.sh); nothing else should run.
#   bench/physics_error_vs_time.sh [MEDIUM...]   (default: every medium of tests/fit/media.json)
set -euo pipefail
cd "$(dirname "$0")/.."
bench=build/bench/physics_error_bench
[[ -x $bench ]] || { echo "build the benchmarks first: ./scripts/build.sh" >&2; exit 1; }
source bench/debian_packages.sh
installMissing blender python3-numpy gnuplot

media=("$@")
((${#media[@]})) || read -ra media <<<"$(/usr/bin/python3 -c 'import json; print(" ".join(m["name"] for m in json.load(open("tests/fit/media.json"))["media"]))')"
views=$(/usr/bin/python3 -c 'import json; print(" ".join(v["name"] for v in json.load(open("tests/fit/views.json"))["views"] if v["split"] == "test"))')
names=()
for m in "${media[@]}"; do for v in $views; do names+=("$m-$v"); done; done
scripts/fit/render_references.py --series 1 4 16 64 256 --series-dir build/physics-series --only "${names[@]}"

results=bench/results/physics_error_vs_time
"$bench" build/physics-series "${media[@]}" >"$results.csv"
/usr/bin/python3 bench/physics_error_summary.py "$results.csv" "$results.txt" "$results.dat"
cat "$results.txt"
gnuplot <<GNUPLOT
set terminal pngcairo size 1000,650 noenhanced
set output '$results.png'
set grid
set logscale xy
set xlabel 'seconds a view (2-core machine; lucent on lavapipe, Cycles on the CPU)'
set ylabel 'relative RMSE against Cycles at 512 samples (mean over the held-out views)'
set title 'Held-out views of every preset: error against time (bench/physics_error_vs_time.sh)'
set key top right
set yrange [0.05:3]
plot '$results.dat' index 0 using 2:3 with linespoints pointsize 1.2 title columnheader(1), \
     for [i=1:2] '$results.dat' index i using 2:3 with points pointsize 1.2 title columnheader(1), \
     '$results.dat' index 0 using 2:3:4 with labels offset 0,0.9 font ',8' notitle, \
     for [i=1:2] '$results.dat' index i using 2:3:4 with labels rotate by 60 left offset 0,0.7 font ',7' notitle
GNUPLOT
rm -f "$results.dat"
echo "$results.png"
