#!/usr/bin/env bash
# Fits the preset of every medium of tests/fit/media.json (issue 16, docs/presets.md) with
# `lucent fit` on its manifest (both falloffs of the occlusion law and the transmittance law), records the result in tests/fit/results/MEDIUM.json, and
# publishes it (scripts/fit/publish_presets.py): the presets into the scene schema, the table
# into docs/presets.md, the picture into docs/presets/. The references must exist
# (scripts/fit/render_references.py, which needs Blender). Run from anywhere, after a build:
#   scripts/fit/fit_presets.sh [EVALUATIONS]
set -euo pipefail
cd "$(dirname "$0")/../.."
evaluations=${1:-150}
lucent=build/server/lucent
[[ -x $lucent ]] || { echo "build lucent first: ./scripts/build.sh" >&2; exit 1; }
mkdir -p tests/fit/results
for medium in $(python3 -c 'import json; print(" ".join(m["name"] for m in json.load(open("tests/fit/media.json"))["media"]))'); do
  echo "== $medium"
  mkdir -p "build/fit-images/$medium"
  "$lucent" fit "tests/fit/$medium.fit.json" --falloff all --evaluations "$evaluations" -o "tests/fit/results/$medium.json" --images "build/fit-images/$medium"
done
scripts/fit/publish_presets.py
