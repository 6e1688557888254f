#!/usr/bin/env bash
# A contact sheet of every test model (tests/assets/*/, not their variants in subfolders), one thumbnail each with the default
# scene and whatever flags follow, labelled, in one PNG: what a user of a thumbnail pipeline
# would see; prints the models' names in the sheet's order. Needs a build (scripts/build.sh) and oiiotool (openimageio-tools).
#   scripts/contact_sheet.sh OUT.png [lucent render flags...]
#   scripts/contact_sheet.sh before.png --environment none
#   LUCENT=/elsewhere/build/server/lucent scripts/contact_sheet.sh old.png   # another build's
set -euo pipefail
out=$1
shift
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
models=()
while IFS= read -r model; do models+=("$model"); done < <(find "$root/tests/assets" -mindepth 2 -maxdepth 2 \( -name '*.glb' -o -name '*.gltf' \) | sort)
"${LUCENT:-$root/build/server/lucent}" render "${models[@]}" --out-dir "$work" --width 256 --height 256 --background 1,1,1 -q "$@" >/dev/null 2>&1
# In the models' alphabetical order, six a row (oiiotool's --text needs fonts Debian's build lacks).
tiles=()
for model in "${models[@]}"; do
  name=$(basename "${model%.*}")
  tiles+=("$work/$name.png")
  echo "$name"
done
oiiotool "${tiles[@]}" --mosaic:pad=4 6x$(((${#tiles[@]} + 5) / 6)) -o "$out"
echo "$out"
