add_library(lucent_gltf STATIC
  glb_container.cpp
  gltf_parse.cpp
  gltf_properties.cpp
  accessor_reader.cpp
  gltf_loader.cpp
  animation_pose.cpp
  morph_targets.cpp
  skinning.cpp
  specular_glossiness.cpp
  gltf_rewrite.cpp
  compressed_geometry.cpp
  meshopt_decode.cpp
  draco_decode.cpp
  gltf_writer.cpp)
target_link_libraries(lucent_gltf PUBLIC lucent_image lucent_model lucent_core
                      PRIVATE tinygltf meshoptimizer::meshoptimizer draco::draco)
