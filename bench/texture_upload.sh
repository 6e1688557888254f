#!/usr/bin/env bash
# The upload stage (`lucent render -v`: textures decoded, mipmapped and copied to the device, and
# the frame's tables) of the three texture-heavy test models at SIZE^2 (512 unless SIZE is set),
# cold (one process a render), for lucent commands side by side: runs alternate between them,
# and the median of each is printed. A command is split on spaces, so that it can set the
# environment:
#   [SIZE=N] bench/texture_upload.sh [RUNS] [COMMAND...]
#   bench/texture_upload.sh 7 /tmp/old/lucent build/server/lucent "env GLIBC_TUNABLES=glibc.malloc.hugetlb=1 build/server/lucent"
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
size=${SIZE:-512}
shift || true
binaries=("$@")
((${#binaries[@]})) || binaries=(build/server/lucent)
models=(CesiumMilkTruck/CesiumMilkTruck.glb NormalTangentMirrorTest/NormalTangentMirrorTest.glb
        GlassHurricaneCandleHolder/GlassHurricaneCandleHolder.glb)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
median() { sort -n | awk '{v[NR] = $1} END {print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2)}'; }
printf '%-30s' model
for b in "${binaries[@]}"; do printf ' | %s' "$b"; done
echo
for m in "${models[@]}"; do
  for ((r = 0; r < runs; ++r)); do
    for i in "${!binaries[@]}"; do
      # shellcheck disable=SC2086 # split on purpose: a command may start with env
      ${binaries[$i]} render "tests/assets/$m" -o "$out/image.png" --width "$size" --height "$size" -v 2>&1 |
        sed -n 's/.* upload \([0-9.]*\) ms.*/\1/p' | head -1 >> "$out/$i"
    done
  done
  printf '%-30s' "$(basename "$m" .glb)"
  for i in "${!binaries[@]}"; do printf ' | %8.1f ms' "$(median < "$out/$i")"; rm "$out/$i"; done
  echo
done
