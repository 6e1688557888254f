# The schema is compiled in: schemas/scene.schema.json is the one source of truth.
file(READ ${PROJECT_SOURCE_DIR}/schemas/scene.schema.json LUCENT_SCENE_SCHEMA)
configure_file(scene_schema.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/scene_schema.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/schemas/scene.schema.json)

add_library(lucent_renderer STATIC
  error.cpp
  bounded_json.cpp
  scene_description.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/scene_schema.cpp
  glb_container.cpp
  gltf_loader.cpp
  gltf_rewrite.cpp
  compressed_geometry.cpp
  meshopt_decode.cpp
  draco_decode.cpp
  gltf_writer.cpp
  resolved_scene.cpp
  texture_decode.cpp
  vulkan_context.cpp
  gpu_scene.cpp
  renderer.cpp
  image_output.cpp
  image_codec.cpp
  procedural_mesh.cpp
  process_settings.cpp)
target_include_directories(lucent_renderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(lucent_renderer PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_ENABLE_EXPERIMENTAL
                           VULKAN_HPP_NO_CONSTRUCTORS_DISABLED)
target_link_libraries(lucent_renderer
  PUBLIC Vulkan::Vulkan
  PRIVATE lucent_shaders tinygltf meshoptimizer::meshoptimizer draco::draco PkgConfig::STB Threads::Threads ${CMAKE_DL_LIBS})

# OpenImageIO, in a module loaded on the first image written (image_codec.h says why).
add_library(lucent_image_codec MODULE image_codec_module.cpp)
target_link_libraries(lucent_image_codec PRIVATE PkgConfig::OIIO)
set_target_properties(lucent_image_codec PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
target_compile_definitions(lucent_renderer PRIVATE LUCENT_IMAGE_CODEC_BUILD_PATH="$<TARGET_FILE:lucent_image_codec>")
add_dependencies(lucent_renderer lucent_image_codec)
