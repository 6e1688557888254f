#!/usr/bin/env bash
# Installs, builds, and renders the built-in demo: a translucent torus lit from behind.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
./build/server/lucent demo -o lucent-demo.png
