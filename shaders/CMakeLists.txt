file(GLOB shader_includes ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
lucent_embed_shaders(
  TARGET lucent_shaders
  SOURCES gbuffer.vert gbuffer.frag forward.frag shadow.vert shadow.frag lighting.comp resolve.comp fxaa.comp
  # The lighting pass over a G-buffer of Float precision (renderer/gpu/frame_targets.h), and the
  # shadow pass's vertex stage of masked casters: gbuffer.vert projecting into a light's view
  # (renderer/gpu/shadow_pass.h).
  VARIANTS lighting.comp=FLOAT_GBUFFER gbuffer.vert=SHADOW_CASTER
  DEPENDS ${shader_includes})
# gpu_interface.h: the limits, enums and bindings that the renderer's C++ shares with the shaders.
target_include_directories(lucent_shaders INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
