add_executable(render_bench render_bench.cpp)
target_compile_definitions(render_bench PRIVATE LUCENT_ASSETS_DIR="${PROJECT_SOURCE_DIR}/tests/assets" LUCENT_BINARY="$<TARGET_FILE:lucent>")
target_link_libraries(render_bench PRIVATE lucent_renderer)
add_dependencies(render_bench lucent)

add_executable(bake_bench bake_bench.cpp)
target_compile_definitions(bake_bench PRIVATE LUCENT_ASSETS_DIR="${PROJECT_SOURCE_DIR}/tests/assets")
target_link_libraries(bake_bench PRIVATE lucent_pipeline)

add_executable(serve_bench serve_bench.cpp)
target_compile_definitions(serve_bench PRIVATE LUCENT_ASSETS_DIR="${PROJECT_SOURCE_DIR}/tests/assets" LUCENT_BINARY="$<TARGET_FILE:lucent>")
target_include_directories(serve_bench PRIVATE ${PROJECT_SOURCE_DIR}/renderer)  # core/elapsed.h: one "ms since"
target_link_libraries(serve_bench PRIVATE PkgConfig::HTTPLIB Threads::Threads)
add_dependencies(serve_bench lucent)

add_executable(encode_bench encode_bench.cpp)
target_compile_definitions(encode_bench PRIVATE LUCENT_ASSETS_DIR="${PROJECT_SOURCE_DIR}/tests/assets")
target_link_libraries(encode_bench PRIVATE lucent_renderer)

add_executable(environment_bench environment_bench.cpp)
target_link_libraries(environment_bench PRIVATE lucent_renderer)

add_executable(image_error_bench image_error_bench.cpp)
target_compile_definitions(image_error_bench PRIVATE LUCENT_ASSETS_DIR="${PROJECT_SOURCE_DIR}/tests/assets")
target_link_libraries(image_error_bench PRIVATE lucent_pipeline)

add_executable(physics_error_bench physics_error_bench.cpp)
target_compile_definitions(physics_error_bench PRIVATE LUCENT_FIT_DIR="${PROJECT_SOURCE_DIR}/tests/fit")
target_link_libraries(physics_error_bench PRIVATE lucent_fit)

add_executable(load_bench load_bench.cpp)
target_compile_definitions(load_bench PRIVATE LUCENT_ASSETS_DIR="${PROJECT_SOURCE_DIR}/tests/assets")
target_link_libraries(load_bench PRIVATE lucent_renderer)
