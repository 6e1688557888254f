#!/usr/bin/env bash
# Installs what is missing and builds lucent, its tests and its benchmarks into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLUCENT_BUILD_BENCH=ON >/dev/null
cmake --build build --parallel "$(nproc)"
