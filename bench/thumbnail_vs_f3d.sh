#!/usr/bin/env bash
# Cold thumbnails as a thumbnail pipeline calls them, lucent against f3d: one process a model,
# 512x512 PNG, the median of N alternating runs each (issue 11, goal 1). lucent's Mesa shader
# cache and f3d's are warm after the first run of each.
#   bench/thumbnail_vs_f3d.sh [N] [MODEL...]
# Installs f3d and Xvfb from Debian when they are missing (the benchmark's own set-up, never
# the tests').
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
shift || true
models=("$@")
((${#models[@]})) || models=(tests/assets/StanfordBunny-144k/bunny-144k.glb tests/assets/StanfordBunny-5k/bunny.glb)
lucent=build/server/lucent
[[ -x $lucent ]] || { echo "build lucent first: ./scripts/build.sh" >&2; exit 1; }

source bench/f3d_setup.sh

out=$(mktemp -d)
trap 'stopXvfb; rm -rf "$out"' EXIT
export LUCENT_CACHE_DIR=$out/cache
startXvfb

wallMs() {
  local start end
  start=$(date +%s%N)
  "$@" >/dev/null 2>&1 || { echo "failed: $*" >&2; exit 1; }
  end=$(date +%s%N)
  echo $(((end - start) / 1000000))
}
median() { printf '%s\n' "$@" | sort -n | sed -n "$((($# + 1) / 2))p"; }

printf '%-28s %12s %12s %12s\n' model "lucent ms" "f3d ms" "lucent/f3d"
for model in "${models[@]}"; do
  lucentRun=("$lucent" render "$model" -o "$out/lucent.png")
  f3dRun=(f3d --output="$out/f3d.png" --resolution=512,512 "$model")
  wallMs "${lucentRun[@]}" >/dev/null  # warm both shader caches
  wallMs "${f3dRun[@]}" >/dev/null
  l=() f=()
  for ((i = 0; i < runs; ++i)); do
    l+=("$(wallMs "${lucentRun[@]}")")
    f+=("$(wallMs "${f3dRun[@]}")")
  done
  lm=$(median "${l[@]}") fm=$(median "${f[@]}")
  printf '%-28s %12s %12s %12s\n' "$(basename "$model")" "$lm" "$fm" "$(awk -v a="$lm" -v b="$fm" 'BEGIN {printf "%.2f", a / b}')"
done
