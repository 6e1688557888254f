#!/usr/bin/env bash
# Installs the npm tools the tests run into BUILD_DIR/tools (a no-op when they are there):
# the Khronos glTF validator, which the bake tests run on every GLB lucent writes;
# playwright-core, which drives Debian's Chromium in the preview page's test (no browser download);
# kubernetes-models and yaml, which check deploy/k8s against the Kubernetes API's schema.
# @redocly/cli, which lints the HTTP API's OpenAPI description as the server serves it.
#   scripts/install-node-tools.sh BUILD_DIR
set -euo pipefail
build=$1
tools=(gltf-validator@2.0.0-dev.3.10 playwright-core@1.64.1 kubernetes-models@5.1.0 yaml@2.6.1 @redocly/cli@2.77.0)
for tool in "${tools[@]}"; do
  if [[ ! -d $build/tools/node_modules/${tool%@*} ]]; then
    npm install --prefix "$build/tools" --no-audit --no-fund --silent "${tools[@]}"
    break
  fi
done
