add_executable(lucent main.cpp render_command.cpp bake_command.cpp thickness_bakes.cpp cache_dir.cpp)
target_compile_definitions(lucent PRIVATE LUCENT_VERSION="${PROJECT_VERSION}")
target_link_libraries(lucent PRIVATE lucent_renderer lucent_baker)
