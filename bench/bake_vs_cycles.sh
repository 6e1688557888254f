#!/usr/bin/env bash
# The thickness bake against its peer (issue 11, goal 4): `lucent bake` of a model's map and
# Blender's Cycles baking the same inside ambient occlusion (bench/cycles/inside_ao_bake.py:
# same map size, rays a texel and distance), side by side in one run, the median of N
# alternating runs each. Two ratios: wall time of the whole process (what a pipeline waits
# for), and the bake alone (Cycles' bake call; lucent's "rays in S s").
#   bench/bake_vs_cycles.sh [N] [MODEL] [RESOLUTION] [RAYS]
# Installs Blender and numpy from Debian when they are missing (the benchmark's own set-up,
# never the tests').
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-3}
model=${2:-tests/assets/StanfordBunny-5k/bunny.glb}
resolution=${3:-512}
rays=${4:-64}
lucent=build/server/lucent
[[ -x $lucent ]] || { echo "build lucent first: ./scripts/build.sh" >&2; exit 1; }

source bench/debian_packages.sh
installMissing blender python3-numpy

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
msSince() { echo $((($(date +%s%N) - $1) / 1000000)); }
median() { printf '%s\n' "$@" | sort -n | sed -n "$((($# + 1) / 2))p"; }

lucentWall=() lucentBake=() cyclesWall=() cyclesBake=()
for ((i = 0; i < runs; ++i)); do
  rm -rf "$out/cache"  # every run bakes: no cache hit
  start=$(date +%s%N)
  line=$("$lucent" bake "$model" -o "$out/lucent.png" --resolution "$resolution" --samples "$rays" --cache-dir "$out/cache" 2>/dev/null)
  lucentWall+=("$(msSince "$start")")
  lucentBake+=("$(sed -n 's/.* rays in \([0-9.]*\) s .*/\1/p' <<<"$line" | awk '{printf "%d", $1 * 1000}')")
  start=$(date +%s%N)
  line=$(blender -b --factory-startup --python bench/cycles/inside_ao_bake.py -- "$model" "$out/cycles.exr" "$resolution" "$rays" 2>/dev/null |
    grep "cycles bake")
  cyclesWall+=("$(msSince "$start")")
  cyclesBake+=("$(awk '{printf "%d", $3 * 1000}' <<<"$line")")
done
lw=$(median "${lucentWall[@]}") lb=$(median "${lucentBake[@]}") cw=$(median "${cyclesWall[@]}") cb=$(median "${cyclesBake[@]}")
echo "$(basename "$model"), ${resolution}x${resolution} map, $rays rays a texel, median of $runs runs each"
printf '%-22s %12s %12s %12s\n' "" "lucent ms" "Cycles ms" "lucent/Cycles"
printf '%-22s %12s %12s %12s\n' "process wall time" "$lw" "$cw" "$(awk -v a="$lw" -v b="$cw" 'BEGIN {printf "%.2f", a / b}')"
printf '%-22s %12s %12s %12s\n' "bake alone" "$lb" "$cb" "$(awk -v a="$lb" -v b="$cb" 'BEGIN {printf "%.2f", a / b}')"
