# What the command line and the HTTP service share: the bake step between the two
# libraries, and where caches live.
add_library(lucent_service STATIC thickness_bakes.cpp cache_dir.cpp)
target_include_directories(lucent_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lucent_service PUBLIC lucent_renderer lucent_baker)

add_executable(lucent main.cpp render_command.cpp bake_command.cpp)
target_compile_definitions(lucent PRIVATE LUCENT_VERSION="${PROJECT_VERSION}")
target_link_libraries(lucent PRIVATE lucent_service)
