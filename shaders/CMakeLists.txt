file(GLOB shader_includes ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
lucent_embed_shaders(
  TARGET lucent_shaders
  SOURCES gbuffer.vert gbuffer.frag lighting.comp resolve.comp fxaa.comp
  DEPENDS ${shader_includes})
