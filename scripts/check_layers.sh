#!/usr/bin/env bash
# Checks the renderer's layering (renderer/CMakeLists.txt, docs/architecture.md): a file in
# renderer/<layer>/ includes only headers of its own layer and of the layers beneath it.
# Prints each include that breaks the rule; exits 1 if there is one.
set -euo pipefail
cd "$(dirname "$0")/../renderer"
declare -A beneath=(
  [core]=""
  [model]="core"
  [scene]="core model"
  [image]="core model scene"
  [gltf]="core model scene image"
  [gpu]="core model scene image shaders"
)
status=0
for layer in "${!beneath[@]}"; do
  allowed=" $layer ${beneath[$layer]} "
  while IFS=: read -r file _ included; do
    target=${included%%/*}
    if [[ "$allowed" != *" $target "* ]]; then
      echo "renderer/$file includes $included: $layer may include only$allowed"
      status=1
    fi
  done < <(grep -rHo '#include "[a-z]*/[a-z_]*\.h"' "$layer" | sed 's/#include "\(.*\)"/\1/' | sed 's/:/::/')
done
exit $status
