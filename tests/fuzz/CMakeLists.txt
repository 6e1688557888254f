# The fuzz targets (fuzz_targets.h): replayed over the regression files in every build, and
# built as libFuzzer binaries with -DLUCENT_FUZZ=ON under clang (scripts/fuzz.sh).
add_library(lucent_fuzz_targets STATIC gltf_target.cpp scene_target.cpp request_target.cpp environment_target.cpp bake_entry_target.cpp
                                       manifest_target.cpp texture_target.cpp)
target_link_libraries(lucent_fuzz_targets PUBLIC lucent_service PRIVATE PkgConfig::HTTPLIB)

add_executable(fuzz_replay_tests replay_test.cpp)
target_compile_definitions(fuzz_replay_tests PRIVATE LUCENT_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/regressions")
target_link_libraries(fuzz_replay_tests PRIVATE lucent_fuzz_targets GTest::gtest_main)
gtest_discover_tests(fuzz_replay_tests DISCOVERY_TIMEOUT 60)

if(LUCENT_FUZZ)
  foreach(target gltfLoader sceneParser requestParser environmentDecoder bakeEntryParser manifestParser textureDecoder)
    add_executable(fuzz_${target} fuzz_main.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE LUCENT_FUZZ_TARGET=${target})
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE lucent_fuzz_targets)
  endforeach()
endif()
