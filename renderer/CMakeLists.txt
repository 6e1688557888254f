# The renderer: one static library per layer, each linking only the layers beneath it
# (docs/architecture.md draws the arrows). Headers are included by layer ("scene/...").
#
#   core   errors, cancellation, bounded arithmetic and JSON, the file policy, numbers as text,
#          and the bake settings (the one type and table the scene and the baker share)
#   model  the flattened model (plain data) and the built-in meshes
#   image  image formats and encoding (PNG, JPEG, WebP, EXR), texture decoding
#   scene  the scene format: schema validation, defaults, resolution against a model
#   gltf   glTF 2.0 in (loading, meshopt and Draco) and out (GLB with baked thickness)
#   environment  image-based lighting on the CPU: the studio, .hdr/.exr maps, SH, prefilter, BRDF table
#   gpu    Vulkan: the device, GPU-resident scenes, the deferred passes, read-back
# The target link lines of the layers are the one statement of the arrows: the layering test
# (scripts/check_layers.sh) reads them from the targets.
set(LUCENT_RENDERER_LAYERS core model image scene gltf environment gpu CACHE INTERNAL "the renderer's layers, lowest first")
foreach(layer IN LISTS LUCENT_RENDERER_LAYERS)
  add_subdirectory(${layer})
endforeach()

# Everything, for the command line, the service, the tests and the benchmarks.
add_library(lucent_renderer INTERFACE)
list(TRANSFORM LUCENT_RENDERER_LAYERS PREPEND lucent_ OUTPUT_VARIABLE layer_targets)
target_link_libraries(lucent_renderer INTERFACE ${layer_targets})
