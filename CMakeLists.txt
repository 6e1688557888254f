cmake_minimum_required(VERSION 3.25)
project(lucent VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)

# Sanitizer builds (scripts/sanitize.sh, scripts/fuzz.sh): every target instrumented.
option(LUCENT_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LUCENT_FUZZ "also build the libFuzzer targets (clang; implies LUCENT_SANITIZE)" OFF)
if(LUCENT_SANITIZE OR LUCENT_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LUCENT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Vulkan REQUIRED)

find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)  # the tests' independent PNG decoder
pkg_check_modules(JPEG REQUIRED IMPORTED_TARGET libjpeg)  # libjpeg-turbo: JPEG textures (image/texture_decode.h)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)  # PNG without OpenImageIO (image/png_encoder.h)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp)  # WebP without OpenImageIO (image/webp_encoder.h)
pkg_check_modules(WEBPMUX REQUIRED IMPORTED_TARGET libwebpmux)  # its animations (encodeWebpAnimation)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
pkg_check_modules(HIREDIS REQUIRED IMPORTED_TARGET hiredis)  # the bake cache replicas share (server/pipeline/redis_bake_store.h)
find_package(CLI11 CONFIG REQUIRED)  # the command line's arguments (server/cli/command_line.h)
find_package(TinyGLTF REQUIRED)
find_package(meshoptimizer REQUIRED)  # EXT_meshopt_compression
find_package(draco REQUIRED)          # KHR_draco_mesh_compression
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(NLopt CONFIG REQUIRED)  # the translucency fit's optimiser, BOBYQA (server/fit/translucency_fit.h)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

include(cmake/Shaders.cmake)

add_subdirectory(shaders)
add_subdirectory(renderer)
add_subdirectory(baker)
add_subdirectory(server)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
# The benchmarks (bench/), built only when asked: scripts/build.sh (the tests' and CI's build)
# asks; the demo's build does not.
option(LUCENT_BUILD_BENCH "also build the benchmarks in bench/" OFF)
if(LUCENT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
