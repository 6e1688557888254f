#!/usr/bin/env bash
# Many thumbnails as a pipeline makes them (issue 11, goal 2): every model of tests/assets at
# 512x512 PNG, three ways side by side in one run:
#   f3d loop     one `f3d --output` process a model (OpenGL under Xvfb)
#   lucent loop  one `lucent render MODEL -o OUT` process a model
#   lucent batch one `lucent render --manifest` process for them all
# Prints each way's wall time (the median of N rounds, the ways alternating within a round) and
# the batch's ratio to each loop. Installs f3d and Xvfb from Debian when they are missing (the
# benchmark's own set-up, never the tests').
#   bench/batch_vs_loop.sh [N]
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-3}
lucent=$PWD/build/server/lucent
[[ -x $lucent ]] || { echo "build lucent first: ./scripts/build.sh" >&2; exit 1; }
source bench/f3d_setup.sh

mapfile -t models < <(find "$PWD/tests/assets" -name '*.glb' -o -name '*.gltf' | sort)
out=$(mktemp -d)
trap 'stopXvfb; rm -rf "$out"' EXIT
export LUCENT_CACHE_DIR=$out/cache
startXvfb

# One manifest line a model, named by its path under tests/assets (three models are Box.gltf).
manifest=$out/all.jsonl
for m in "${models[@]}"; do
  name=${m#"$PWD/tests/assets/"}
  printf '{"output": "%s.png", "scene": {"model": {"uri": "%s"}}}\n' "${name//\//_}" "$m"
done >"$manifest"

f3dFailed=0
f3dLoop() {
  f3dFailed=0
  for m in "${models[@]}"; do f3d --output="$out/f3d.png" --resolution=512,512 "$m" >/dev/null 2>&1 || f3dFailed=$((f3dFailed + 1)); done
}
# A model lucent cannot render fails in the loop and in the batch alike; the last line says so.
lucentFailed=0
lucentLoop() {
  lucentFailed=0
  for m in "${models[@]}"; do "$lucent" render "$m" -o "$out/loop.png" >/dev/null 2>&1 || lucentFailed=$((lucentFailed + 1)); done
}
lucentBatch() { "$lucent" render --manifest "$manifest" --out-dir "$out/batch" >/dev/null 2>&1 || true; }

wallMs() {
  local start
  start=$(date +%s%N)
  "$@"
  echo $((($(date +%s%N) - start) / 1000000))
}
median() { printf '%s\n' "$@" | sort -n | sed -n "$((($# + 1) / 2))p"; }

lucentBatch; lucentLoop; f3dLoop  # warm both shader caches and the page cache
f=() l=() b=()
for ((i = 0; i < rounds; ++i)); do
  f+=("$(wallMs f3dLoop)")
  l+=("$(wallMs lucentLoop)")
  b+=("$(wallMs lucentBatch)")
done
fm=$(median "${f[@]}") lm=$(median "${l[@]}") bm=$(median "${b[@]}")
echo "${#models[@]} models at 512x512 PNG, median of $rounds rounds (f3d could not read $f3dFailed of them, lucent $lucentFailed)"
printf '%-14s %10s %14s\n' way "wall ms" "batch speed-up"
printf '%-14s %10s %14s\n' "f3d loop" "$fm" "$(awk -v a="$fm" -v b="$bm" 'BEGIN {printf "%.1fx", a / b}')"
printf '%-14s %10s %14s\n' "lucent loop" "$lm" "$(awk -v a="$lm" -v b="$bm" 'BEGIN {printf "%.1fx", a / b}')"
printf '%-14s %10s %14s\n' "lucent batch" "$bm" "1.0x"
