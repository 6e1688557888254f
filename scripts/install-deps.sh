#!/usr/bin/env bash
# Installs every Debian 12 package lucent needs to build, test and benchmark.
# Both README commands and .ci/run call this; it is a no-op when all are present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config ninja-build
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools
  libglm-dev libtinygltf-dev libmeshoptimizer-dev libdraco-dev libstb-dev nlohmann-json3-dev libvalijson-dev libspng-dev libjpeg62-turbo-dev libwebp-dev
  libopenimageio-dev openimageio-tools
  libembree-dev libtbb-dev
  libcpp-httplib-dev libssl-dev libcli11-dev libhiredis-dev
  libnlopt-dev libnlopt-cxx-dev  # the translucency fit's optimiser (server/fit/translucency_fit.h)
  libgtest-dev libgmock-dev libbenchmark-dev
  curl python3 nodejs
)
# What only the tests and benchmarks run; LUCENT_DEPS=build leaves them out (the container
# image's build stage, deploy/container/Containerfile).
test_packages=(
  gnuplot-nox             # the benchmarks' plots
  chromium                # the preview page's browser test (tests/browser)
  slurm-wlm munge         # a sweep on a real single-node Slurm (tests/slurm)
  redis-server            # the shared bake cache's tests, against a real Redis on loopback
  clang-format-14         # the sources' format, checked by a test (scripts/check_format.sh)
)
[[ ${LUCENT_DEPS:-all} == build ]] || packages+=("${test_packages[@]}")

# npm (for the glTF validator the tests run) comes with some builds of nodejs; Debian's own
# nodejs needs the separate npm package.
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo_cmd=""
  [[ $(id -u) -ne 0 ]] && sudo_cmd="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo_cmd apt-get update -qq
  $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
