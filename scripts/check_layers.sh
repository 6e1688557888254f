#!/usr/bin/env bash
# Checks a folder's layering (renderer/'s libraries, server/'s parts): a file in FOLDER/<layer>/
# includes only headers of its own layer and of the layers it links, directly or through others.
# The links come as arguments, one "layer:uses,uses" each, read by tests/CMakeLists.txt from the
# targets' link lines:
#   scripts/check_layers.sh renderer core: model:core scene:model,core ...
#   scripts/check_layers.sh server pipeline: service:pipeline fit:pipeline cli:service,fit
# Prints each include that breaks the rule; exits 1 if there is one.
set -euo pipefail
folder=$1
shift
cd "$(dirname "$0")/../$folder"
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
      echo "$folder/$file includes $included: $layer may include only$allowed"
      status=1
    fi
  done < <(grep -rHo '#include "[a-z]*/[a-z_]*\.h"' "$layer" | sed 's/#include "\(.*\)"/\1/' | sed 's/:/::/')
done
exit $status
