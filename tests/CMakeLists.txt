find_package(GTest REQUIRED)

# Sanitized builds widen the tests' time and memory budgets (budget_scale.h).
if(LUCENT_SANITIZE OR LUCENT_FUZZ)
  add_compile_definitions(LUCENT_SANITIZED)
endif()
include(GoogleTest)

set(LUCENT_ASSETS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/assets)

# The renderer's layers that can be tested on their own, each linking only its library (and what
# it links), so that the tests' links hold the layering too.
add_executable(scene_tests scene/bake_settings_test.cpp scene/scene_schema_test.cpp scene/scene_validation_test.cpp
                           scene/translucency_preset_test.cpp)
target_link_libraries(scene_tests PRIVATE lucent_scene GTest::gtest_main)
gtest_discover_tests(scene_tests DISCOVERY_TIMEOUT 60)
add_executable(image_tests image/mip_chain_test.cpp image/png_encoder_test.cpp image/webp_encoder_test.cpp)
target_link_libraries(image_tests PRIVATE lucent_image PkgConfig::WEBP PkgConfig::STB GTest::gtest_main)  # decoders to read back
gtest_discover_tests(image_tests DISCOVERY_TIMEOUT 60)

# The renderer library on its own, its GPU layer with every layer beneath: no CLI, no HTTP.
add_executable(renderer_tests
  renderer/gpu_test.cpp
  renderer/shading_reference.cpp
  renderer/reference_occluders.cpp
  renderer/shadow_test.cpp
  renderer/frame_reuse_test.cpp
  renderer/texture_decode_test.cpp
  renderer/texture_override_test.cpp
  renderer/shading_accuracy_test.cpp
  renderer/stress_test.cpp
  renderer/layer_test.cpp
  renderer/model_test.cpp
  renderer/instancing_test.cpp
  renderer/finest_mip_level_test.cpp
  renderer/points_and_lines_test.cpp
  renderer/animation_test.cpp
  renderer/reference_animation.cpp
  renderer/hostile_gltf_test.cpp
  renderer/texture_sampling_test.cpp
  renderer/material_inputs_test.cpp
  renderer/compressed_geometry_test.cpp
  renderer/environment_test.cpp)
target_compile_definitions(renderer_tests PRIVATE LUCENT_ASSETS_DIR="${LUCENT_ASSETS_DIR}")
target_include_directories(renderer_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(renderer_tests PRIVATE lucent_renderer lucent_shaders meshoptimizer::meshoptimizer PkgConfig::WEBP PkgConfig::STB PkgConfig::JPEG PkgConfig::SPNG GTest::gtest_main)
gtest_discover_tests(renderer_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "LUCENT_VALIDATION=1")

# The baker on its own: closed forms, rules, cache.
add_executable(baker_tests
  baker/shapes.cpp
  baker/closed_form_test.cpp
  baker/baker_rules_test.cpp
  baker/bake_cache_test.cpp)
target_include_directories(baker_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(baker_tests PRIVATE lucent_baker lucent_core GTest::gtest_main)
gtest_discover_tests(baker_tests DISCOVERY_TIMEOUT 60)

# The real binary, run as a user would.
# The glTF validator comes from npm (scripts/install-deps.sh puts it in build/tools).
set(LUCENT_GLTF_VALIDATOR ${PROJECT_BINARY_DIR}/tools/node_modules/gltf-validator)
add_executable(e2e_tests e2e/cli_test.cpp e2e/batch_cli_test.cpp e2e/bake_cli_test.cpp e2e/serve_test.cpp)
target_compile_definitions(e2e_tests PRIVATE LUCENT_ASSETS_DIR="${LUCENT_ASSETS_DIR}" LUCENT_BINARY="$<TARGET_FILE:lucent>"
                           LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LUCENT_GLTF_VALIDATOR="${LUCENT_GLTF_VALIDATOR}")
target_include_directories(e2e_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
pkg_check_modules(WEBPDEMUX REQUIRED IMPORTED_TARGET libwebpdemux)  # reads back the turntable's animations
target_link_libraries(e2e_tests PRIVATE PkgConfig::OIIO PkgConfig::HTTPLIB PkgConfig::WEBPDEMUX OpenSSL::Crypto GTest::gtest_main)
add_dependencies(e2e_tests lucent)
gtest_discover_tests(e2e_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "LUCENT_VALIDATION=1")
add_subdirectory(fuzz)

# The pipeline on its own, linking only it (and what it links): no HTTP, no NLopt, no CLI11.
add_executable(pipeline_tests pipeline/sweep_manifest_test.cpp pipeline/scene_overrides_test.cpp pipeline/model_files_test.cpp
                              pipeline/bake_geometry_test.cpp pipeline/bake_output_test.cpp pipeline/redis_bake_store_test.cpp)
target_compile_definitions(pipeline_tests PRIVATE LUCENT_ASSETS_DIR="${LUCENT_ASSETS_DIR}")
target_include_directories(pipeline_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pipeline_tests PRIVATE lucent_pipeline GTest::gtest_main)
gtest_discover_tests(pipeline_tests DISCOVERY_TIMEOUT 60)

# The service's pieces on their own, and the render service without HTTP: no process, no socket.
add_executable(server_tests server/worker_pool_test.cpp server/model_cache_test.cpp server/problem_and_numbers_test.cpp
                            server/browser_policy_test.cpp server/idle_connections_test.cpp server/render_service_test.cpp)
target_compile_definitions(server_tests PRIVATE LUCENT_ASSETS_DIR="${LUCENT_ASSETS_DIR}")
target_include_directories(server_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(server_tests PRIVATE lucent_service PkgConfig::HTTPLIB GTest::gtest_main)
gtest_discover_tests(server_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "LUCENT_VALIDATION=1")

# The renderer's layers and the server's parts include only those beneath them: each one's
# "name:uses,..." as its target links them (renderer/CMakeLists.txt, server/CMakeLists.txt), so
# the arrows are stated once. The server's cli part is the `lucent` executable.
function(lucent_layer_test folder layers)
  set(graph)
  foreach(layer IN LISTS layers)
    set(target lucent_${layer})
    if(folder STREQUAL "server" AND layer STREQUAL "cli")
      set(target lucent)
    endif()
    get_target_property(links ${target} LINK_LIBRARIES)
    set(uses)
    foreach(link IN LISTS links)
      if(link MATCHES "^lucent_(.+)$" AND CMAKE_MATCH_1 IN_LIST layers)
        list(APPEND uses ${CMAKE_MATCH_1})
      endif()
    endforeach()
    string(JOIN "," uses ${uses})
    list(APPEND graph "${layer}:${uses}")
  endforeach()
  add_test(NAME ${folder}_layers_include_only_beneath COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_layers.sh ${folder} ${graph})
endfunction()
lucent_layer_test(renderer "${LUCENT_RENDERER_LAYERS}")
lucent_layer_test(server "${LUCENT_SERVER_PARTS}")
# Every tracked C++ source in the repository's own format (.clang-format).
add_test(NAME sources_follow_clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)

# The material preview page in Debian's Chromium, driven by playwright-core (scripts/test.sh
# installs it into build/tools), against a real `lucent serve`.
find_program(LUCENT_NODE node REQUIRED)
# The HTTP API's OpenAPI description against the server: Redocly's lint, and each documented status provoked.
add_test(NAME e2e.OpenApiDescribesTheServer
         COMMAND ${LUCENT_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/e2e/openapi_test.mjs $<TARGET_FILE:lucent>
                 ${PROJECT_BINARY_DIR}/tools/node_modules/.bin/redocly ${LUCENT_ASSETS_DIR})
set_tests_properties(e2e.OpenApiDescribesTheServer PROPERTIES TIMEOUT 300 ENVIRONMENT
                     "LUCENT_VALIDATION=1;NODE_PATH=${PROJECT_BINARY_DIR}/tools/node_modules")
set(LUCENT_BROWSER_TEST_ENVIRONMENT
  "LUCENT_VALIDATION=1;LUCENT_BINARY=$<TARGET_FILE:lucent>;LUCENT_ASSETS_DIR=${LUCENT_ASSETS_DIR};LUCENT_TEST_OUTPUT=${PROJECT_BINARY_DIR}/test-output/browser;NODE_PATH=${PROJECT_BINARY_DIR}/tools/node_modules")
add_test(NAME browser.PreviewPage COMMAND ${LUCENT_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/preview_test.mjs)
add_test(NAME browser.MaterialEditor COMMAND ${LUCENT_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/material_editor_test.mjs)
# One at a time: each runs a server and a Chromium, and their timings are printed.
set_tests_properties(browser.PreviewPage browser.MaterialEditor PROPERTIES TIMEOUT 300 RESOURCE_LOCK browser ENVIRONMENT
                     "${LUCENT_BROWSER_TEST_ENVIRONMENT}")

# A sweep on a real single-node Slurm (Debian's slurm-wlm and munge, started on loopback).
add_test(NAME slurm.SweepOnAJobArray COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_sweep_test.sh $<TARGET_FILE:lucent> ${LUCENT_ASSETS_DIR})
set_tests_properties(slurm.SweepOnAJobArray PROPERTIES TIMEOUT 300 ENVIRONMENT "LUCENT_VALIDATION=1")

# The Kubernetes manifests against the Kubernetes API's schema (npm kubernetes-models, which
# scripts/test.sh installs into build/tools).
add_test(NAME deploy.KubernetesManifestsValidate COMMAND ${LUCENT_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/deploy/validate_k8s.mjs ${PROJECT_SOURCE_DIR}/deploy/k8s)
set_tests_properties(deploy.KubernetesManifestsValidate PROPERTIES ENVIRONMENT "NODE_PATH=${PROJECT_BINARY_DIR}/tools/node_modules")
add_test(NAME deploy.SweepJobGeneratesValidatesAndRuns
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deploy/sweep_job_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:lucent> ${LUCENT_ASSETS_DIR} ${LUCENT_NODE})
set_tests_properties(deploy.SweepJobGeneratesValidatesAndRuns
                     PROPERTIES ENVIRONMENT "LUCENT_VALIDATION=1;LUCENT_CACHE_DIR=${PROJECT_BINARY_DIR}/test-cache;NODE_PATH=${PROJECT_BINARY_DIR}/tools/node_modules")

# The translucency fit and its presets, against the Cycles references committed in tests/fit.
add_executable(fit_tests fit/translucency_fit_test.cpp)
target_compile_definitions(fit_tests PRIVATE LUCENT_FIT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fit")
target_link_libraries(fit_tests PRIVATE lucent_fit GTest::gtest_main)
gtest_discover_tests(fit_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "LUCENT_VALIDATION=1")
