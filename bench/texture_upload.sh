#!/usr/bin/env bash
# The upload stage (`lucent render -v`: textures decoded, mipmapped and copied to the device, and
# the frame's tables) of the three texture-heavy test models at 512^2, cold (one process a
# render), for one or two lucent binaries side by side: runs alternate between them, and the
# median of each is printed.
#   bench/texture_upload.sh [RUNS] [LUCENT_A] [LUCENT_B]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
binaries=("${2:-build/server/lucent}")
[[ -n ${3:-} ]] && binaries+=("$3")
models=(CesiumMilkTruck/CesiumMilkTruck.glb NormalTangentMirrorTest/NormalTangentMirrorTest.glb
        GlassHurricaneCandleHolder/GlassHurricaneCandleHolder.glb)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
median() { sort -n | awk '{v[NR] = $1} END {print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2)}'; }
printf '%-30s' model
for b in "${binaries[@]}"; do printf ' %28s' "$b"; done
echo
for m in "${models[@]}"; do
  for ((r = 0; r < runs; ++r)); do
    for i in "${!binaries[@]}"; do
      "${binaries[$i]}" render "tests/assets/$m" -o "$out/image.png" --width 512 --height 512 -v 2>&1 |
        sed -n 's/.* upload \([0-9.]*\) ms.*/\1/p' | head -1 >> "$out/$i"
    done
  done
  printf '%-30s' "$(basename "$m" .glb)"
  for i in "${!binaries[@]}"; do printf ' %25.1f ms' "$(median < "$out/$i")"; rm "$out/$i"; done
  echo
done
