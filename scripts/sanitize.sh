#!/usr/bin/env bash
# Builds every test with AddressSanitizer + UndefinedBehaviorSanitizer into build-asan/ and
# runs them (validation layer on, as in scripts/test.sh). Leak checking is off: Mesa's
# lavapipe and the Vulkan loader keep allocations for the process's life on purpose.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLUCENT_SANITIZE=ON >/dev/null
cmake --build build-asan --parallel "$(nproc)"
./scripts/install-node-tools.sh build-asan
export LUCENT_VALIDATION=1 LUCENT_CACHE_DIR="$PWD/build-asan/test-cache"
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-asan --output-on-failure --timeout 1200 -j 2
