#!/usr/bin/env bash
# Checks the renderer's layering: a file in renderer/<layer>/ includes only headers of its own
# layer and of the layers it links, directly or through others. The links come as arguments,
# one "layer:uses,uses" each, read by tests/CMakeLists.txt from the targets' link lines:
#   scripts/check_layers.sh core: model:core scene:model,core ...
# Prints each include that breaks the rule; exits 1 if there is one.
set -euo pipefail
cd "$(dirname "$0")/../renderer"
declare -A uses
for arg in "$@"; do uses[${arg%%:*}]=${arg#*:}; done

# The layers reachable from $1 through its links, and $1 itself.
reachable() {
  local -A seen=()
  local todo=("$1") layer
  while ((${#todo[@]})); do
    layer=${todo[0]}
    todo=("${todo[@]:1}")
    [[ -n ${seen[$layer]:-} ]] && continue
    seen[$layer]=1
    IFS=, read -ra next <<<"${uses[$layer]:-}"
    todo+=("${next[@]}")
  done
  echo "${!seen[@]}"
}

status=0
for layer in "${!uses[@]}"; do
  allowed=" $(reachable "$layer") "
  while IFS=: read -r file _ included; do
    target=${included%%/*}
    [[ -n ${uses[$target]+known} ]] || continue  # not a layer (shaders/, the generated SPIR-V)
    if [[ "$allowed" != *" $target "* ]]; then
      echo "renderer/$file includes $included: $layer may include only$allowed"
      status=1
    fi
  done < <(grep -rHo '#include "[a-z]*/[a-z_]*\.h"' "$layer" | sed 's/#include "\(.*\)"/\1/' | sed 's/:/::/')
done
exit $status
