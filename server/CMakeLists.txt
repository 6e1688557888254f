# What the command line and the HTTP service share: the bake step between the two
# libraries, and where caches live.
# The material preview page and its sample models, compiled in (server/preview/preview_page.h).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/preview/index.html LUCENT_PREVIEW_PAGE)
configure_file(preview/preview_page.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/preview_page.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/preview/index.html)
set(bunny ${PROJECT_SOURCE_DIR}/tests/assets/StanfordBunny-5k/bunny.glb)
set(head ${PROJECT_SOURCE_DIR}/tests/assets/LeePerrySmith/LeePerrySmith.glb)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/preview_samples.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/preview_samples.cpp "-DENTRIES=bunny.glb=${bunny}|LeePerrySmith.glb=${head}"
          -DFUNCTION=previewSample -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  DEPENDS ${bunny} ${head} ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "embedding the preview's sample models"
  VERBATIM)

add_library(lucent_service STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/preview_page.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/preview_samples.cpp
  thickness_bakes.cpp
  number_text.cpp
  cache_dir.cpp
  uploaded_files.cpp
  problem.cpp
  metrics.cpp
  model_cache.cpp
  model_store.cpp
  redis_bake_store.cpp
  renderer_pool.cpp
  render_service.cpp
  deadline_server.cpp
  idle_connections.cpp
  browser_policy.cpp
  service_request.cpp
  scene_render.cpp
  turntable.cpp
  render_request.cpp
  sweep_manifest.cpp
  translucency_fit.cpp
  http_server.cpp)
target_include_directories(lucent_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/preview)
target_link_libraries(lucent_service PUBLIC lucent_renderer lucent_baker PRIVATE PkgConfig::HTTPLIB PkgConfig::HIREDIS NLopt::nlopt OpenSSL::Crypto Threads::Threads)

add_executable(lucent main.cpp command_line.cpp status_line.cpp bake_progress.cpp batch_render.cpp render_command.cpp bake_command.cpp
                      serve_command.cpp fit_command.cpp)
target_compile_definitions(lucent PRIVATE LUCENT_VERSION="${PROJECT_VERSION}")
target_link_libraries(lucent PRIVATE lucent_service CLI11::CLI11)
