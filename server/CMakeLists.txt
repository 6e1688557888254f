# What the command line and the HTTP service share: the bake step between the two
# libraries, and where caches live.
add_library(lucent_service STATIC
  thickness_bakes.cpp
  number_text.cpp
  cache_dir.cpp
  uploaded_files.cpp
  problem.cpp
  metrics.cpp
  model_cache.cpp
  render_service.cpp
  deadline_server.cpp
  service_request.cpp
  scene_render.cpp
  http_server.cpp)
target_include_directories(lucent_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lucent_service PUBLIC lucent_renderer lucent_baker PRIVATE PkgConfig::HTTPLIB OpenSSL::Crypto Threads::Threads)

add_executable(lucent main.cpp command_line.cpp status_line.cpp bake_progress.cpp render_request.cpp batch_render.cpp render_command.cpp bake_command.cpp
                      serve_command.cpp)
target_compile_definitions(lucent PRIVATE LUCENT_VERSION="${PROJECT_VERSION}")
target_link_libraries(lucent PRIVATE lucent_service CLI11::CLI11)
