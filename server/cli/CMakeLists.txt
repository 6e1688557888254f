# The command line: each command parses its flags (CLI11, the only part that links it) and calls
# the pipeline, the service or the fit; the status line, bake progress and the batch's stages.
add_executable(lucent main.cpp command_line.cpp status_line.cpp bake_progress.cpp batch_render.cpp render_command.cpp bake_command.cpp
                      serve_command.cpp fit_command.cpp cache_dir.cpp)
target_compile_definitions(lucent PRIVATE LUCENT_VERSION="${PROJECT_VERSION}")
target_link_libraries(lucent PRIVATE lucent_service lucent_fit CLI11::CLI11)
# At build/server/lucent, where the README, the scripts and the container image find it.
set_target_properties(lucent PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/server)
