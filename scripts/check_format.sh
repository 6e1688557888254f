#!/usr/bin/env bash
# Fails when a tracked C++ source deviates from the repository's .clang-format (clang-format 14,
# Debian 12's): CTest runs it, so a change keeps the format it found. The fix: clang-format-14 -i FILE.
set -euo pipefail
cd "$(dirname "$0")/.."
git ls-files -z '*.cpp' '*.h' ':!:tests/assets/**' | xargs -0 clang-format-14 --dry-run -Werror
