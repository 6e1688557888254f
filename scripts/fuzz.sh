#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) into build-fuzz/ and runs each for
# SECONDS (default 600) on one core, seeded from the test assets and the regression files.
# A finding is written to build-fuzz/findings/<target>/; once fixed, copy it into
# tests/fuzz/regressions/<target>/ so that every test run replays it.
# Every target runs even after another's finding; the script fails at the end if any found one.
#   ./scripts/fuzz.sh [SECONDS] [TARGET...]
#   targets: gltfLoader sceneParser requestParser environmentDecoder bakeEntryParser manifestParser textureDecoder
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(gltfLoader sceneParser requestParser environmentDecoder bakeEntryParser manifestParser textureDecoder)

./scripts/install-deps.sh
command -v clang++-14 >/dev/null || apt-get install -y -qq --no-install-recommends clang-14 libclang-rt-14-dev
CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLUCENT_FUZZ=ON -DBUILD_TESTING=ON >/dev/null
cmake --build build-fuzz --parallel "$(nproc)" --target "${targets[@]/#/fuzz_}"

declare -A regressions=([gltfLoader]=gltf [sceneParser]=scene [requestParser]=request [environmentDecoder]=environment
                        [bakeEntryParser]=bake-entry [manifestParser]=manifest [textureDecoder]=texture)
found=()
for target in "${targets[@]}"; do
  corpus=build-fuzz/corpus/$target findings=build-fuzz/findings/$target
  mkdir -p "$corpus" "$findings"
  cp -n tests/fuzz/regressions/"${regressions[$target]}"/* "$corpus"/ 2>/dev/null || true
  case $target in
    gltfLoader) find tests/assets -name '*.glb' -size -512k -exec cp -n {} "$corpus"/ \; ;;
    sceneParser) find tests/fuzz/seeds/scene -type f -exec cp -n {} "$corpus"/ \; ;;
    requestParser) find tests/fuzz/seeds/request -type f -exec cp -n {} "$corpus"/ \; ;;
    environmentDecoder) find tests/assets -name '*.hdr' -size -512k -exec cp -n {} "$corpus"/ \; ;;
    manifestParser) find tests/fuzz/seeds/manifest -type f -exec cp -n {} "$corpus"/ \; ;;
    textureDecoder) find tests/assets -name '*.png' -size -64k -exec cp -n {} "$corpus"/ \;
                    find tests/fuzz/seeds/texture -type f -exec cp -n {} "$corpus"/ \; ;;
  esac
  echo "== $target: ${seconds} s"
  ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 \
    ./build-fuzz/tests/fuzz/fuzz_"$target" "$corpus" -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=262144 \
    -artifact_prefix="$findings"/ -print_final_stats=1 2>&1 | grep -E "^#[0-9]+.*(DONE|pulse)|stat::|ERROR|SUMMARY|artifact" | tail -12 ||
    found+=("$target")
  echo "== $target: corpus of $(find "$corpus" -type f | wc -l) inputs"
done
if ((${#found[@]})); then
  echo "findings in: ${found[*]} (build-fuzz/findings/)"
  exit 1
fi
