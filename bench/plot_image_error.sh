#!/usr/bin/env bash
# One plot a knob from image_error_bench's CSV (gnuplot): RMSE of the image against the knob's
# cost (log-log), a line a subject, each point labelled with its setting; for lights, the
# frame's time against the light count.
#   bench/plot_image_error.sh [image_error_bench.csv] [out-dir]
set -euo pipefail
csv=${1:-image_error_bench.csv}
out=${2:-$(dirname "$csv")}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# One data file per (knob, subject): ms, rmse, "setting"; reference rows (rmse 0) left out.
tail -n +2 "$csv" | while IFS=, read -r knob subject setting ms rmse psnr p999; do
  [ "$knob" = lights ] && { echo "${setting%% *} $ms" >>"$tmp/lights-$subject.dat"; continue; }
  [ "$rmse" = 0 ] && continue
  echo "$ms $rmse \"$setting\"" >>"$tmp/$knob-$subject.dat"
done
for knob in $(ls "$tmp" | sed 's/-.*//' | sort -u); do
  plots=""
  for f in "$tmp/$knob"-*.dat; do
    subject=$(basename "$f" .dat); subject=${subject#"$knob"-}
    if [ "$knob" = lights ]; then
      plots+="${plots:+, }'$f' using 1:2 with linespoints title '$subject'"
    else
      plots+="${plots:+, }'$f' using 1:2 with linespoints title '$subject', '$f' using 1:2:3 with labels offset 0,1 font ',8' notitle"
    fi
  done
  if [ "$knob" = lights ]; then
    axes="set logscale x 2; set xlabel 'lights'; set ylabel 'frame (ms)'; set title 'lights: frame time (bunny-144k, 512^2)'"
  else
    axes="set logscale xy; set xlabel 'cost (ms: the frame, or the bake for thickness knobs)'; set ylabel 'RMSE of the image'; set title '$knob: image error against cost'"
  fi
  gnuplot <<GNUPLOT
set terminal pngcairo size 900,600 noenhanced
set output '$out/image_error_$knob.png'
set grid
set key top right
$axes
plot $plots
GNUPLOT
  echo "$out/image_error_$knob.png"
done
