# The device, the scene on it, and the frame: passes that each own their set layouts,
# pipeline variants and descriptor writes (shadow_pass, gbuffer_pass, lighting_pass,
# forward_pass, post_pass), the images they render into (frame_targets, the shadow maps) and
# the read-back; renderer.cpp chains them.
add_library(lucent_gpu STATIC
  vulkan_context.cpp
  process_settings.cpp
  frame_reuse.cpp
  finest_mip_level.cpp
  gpu_scene.cpp
  sampler_cache.cpp
  material_table.cpp
  environment_maps.cpp
  frame_targets.cpp
  frame_descriptors.cpp
  model_pipeline.cpp
  gbuffer_pass.cpp
  forward_pass.cpp
  lighting_pass.cpp
  shadow_views.cpp
  shadow_pass.cpp
  post_pass.cpp
  readback.cpp
  stage_timestamps.cpp
  renderer.cpp)
target_compile_definitions(lucent_gpu PUBLIC VULKAN_HPP_NO_CONSTRUCTORS_DISABLED)
target_link_libraries(lucent_gpu PUBLIC Vulkan::Vulkan lucent_scene lucent_model lucent_image lucent_environment lucent_core
                      PRIVATE lucent_shaders TBB::tbb Threads::Threads)
# Vulkan-Hpp's RAII header costs each file ~10 s to parse; parsed once for the layer instead.
target_precompile_headers(lucent_gpu PRIVATE <vulkan/vulkan_raii.hpp>)
