# The HTTP service on the pipeline: routes, deadlines and idle connections, the model store and
# cache, the worker pool, metrics, problems, and the material preview page with its sample
# models, compiled in (preview/preview_page.h).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/preview/index.html LUCENT_PREVIEW_PAGE)
configure_file(preview/preview_page.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/preview_page.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/preview/index.html)
# The API's OpenAPI description, compiled in: schemas/openapi.json is its one source.
file(READ ${PROJECT_SOURCE_DIR}/schemas/openapi.json LUCENT_API_DESCRIPTION)
configure_file(api_description.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/api_description.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/schemas/openapi.json)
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
  ${CMAKE_CURRENT_BINARY_DIR}/api_description.cpp
  uploaded_files.cpp
  problem.cpp
  metrics.cpp
  model_cache.cpp
  model_store.cpp
  model_summary.cpp
  job_progress.cpp
  renderer_pool.cpp
  render_service.cpp
  deadline_server.cpp
  idle_connections.cpp
  browser_policy.cpp
  service_request.cpp
  http_server.cpp)
target_include_directories(lucent_service PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/preview)
target_link_libraries(lucent_service PUBLIC lucent_pipeline PRIVATE PkgConfig::HTTPLIB Threads::Threads)
