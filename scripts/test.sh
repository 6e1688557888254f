#!/usr/bin/env bash
# Installs, builds, and runs every test (CTest + GoogleTest) with the Vulkan validation layer on.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
./scripts/install-node-tools.sh build
export LUCENT_VALIDATION=1
export LUCENT_CACHE_DIR="$PWD/build/test-cache"
ctest --test-dir build --output-on-failure --timeout 600 -j 2
