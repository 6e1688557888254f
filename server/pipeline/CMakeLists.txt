# What the command line, the service and the fit share: a request loaded and its scene resolved,
# thickness bakes and their stores (the cache folder, Redis), a scene rendered with its views;
# and a sweep's manifest lines, which the command line reads and the manifest fuzz target
# replays (the fuzz targets link libraries, not the executable).
add_library(lucent_pipeline STATIC
  thickness_bakes.cpp
  bake_output.cpp
  redis_bake_store.cpp
  scene_render.cpp
  turntable.cpp
  render_request.cpp
  scene_overrides.cpp
  model_files.cpp
  sweep_manifest.cpp)
target_include_directories(lucent_pipeline PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(lucent_pipeline PUBLIC lucent_renderer lucent_baker PRIVATE PkgConfig::HIREDIS Threads::Threads)
