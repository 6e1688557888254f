#!/usr/bin/env bash
# Installs what the build needs, builds the lucent binary alone (not the tests or benchmarks:
# scripts/build.sh builds those), and renders the built-in demo: a translucent torus lit from behind.
set -euo pipefail
cd "$(dirname "$0")/.."
LUCENT_DEPS=build ./scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build --parallel "$(nproc)" --target lucent
./build/server/lucent demo -o lucent-demo.png
