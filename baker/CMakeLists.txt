# The thickness baker: Embree 3 + oneTBB over plain mesh data. No Vulkan, no HTTP.
add_library(lucent_baker STATIC
  bake_mesh.cpp
  direction_sampler.cpp
  occluder_scene.cpp
  uv_layout.cpp
  vertex_points.cpp
  dilation.cpp
  thickness_baker.cpp
  bake_cache.cpp)
target_include_directories(lucent_baker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lucent_baker PUBLIC embree TBB::tbb lucent_core)  # core: bake_settings.h, checked_math.h, content_hash.h
