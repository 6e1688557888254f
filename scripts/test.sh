#!/usr/bin/env bash
# Installs, builds, and runs every test (CTest + GoogleTest) with the Vulkan validation layer on.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
# The Khronos glTF validator, which the bake tests run on every GLB lucent writes.
# playwright-core, which drives Debian's Chromium in the preview page's test (no browser download);
# kubernetes-models and yaml, which check deploy/k8s against the Kubernetes API's schema.
tools=(gltf-validator@2.0.0-dev.3.10 playwright-core@1.64.1 kubernetes-models@5.1.0 yaml@2.6.1)
for tool in "${tools[@]}"; do
  if [[ ! -d build/tools/node_modules/${tool%@*} ]]; then
    npm install --prefix build/tools --no-audit --no-fund --silent "${tools[@]}"
    break
  fi
done
export LUCENT_VALIDATION=1
export LUCENT_CACHE_DIR="$PWD/build/test-cache"
ctest --test-dir build --output-on-failure --timeout 600 -j 2
