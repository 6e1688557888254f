# The renderer: one static library per layer, each linking only the layers beneath it
# (docs/architecture.md draws the arrows). Headers are included by layer ("scene/...").
#
#   core   errors, cancellation, bounded arithmetic and JSON, the file policy
#   model  the flattened model (plain data) and the built-in meshes
#   scene  the scene format: schema validation, defaults, resolution against a model
#   image  image encoding (PNG, JPEG, WebP, EXR) and texture decoding
#   gltf   glTF 2.0 in (loading, meshopt and Draco) and out (GLB with baked thickness)
#   gpu    Vulkan: the device, GPU-resident scenes, the deferred passes, read-back
add_subdirectory(core)
add_subdirectory(model)
add_subdirectory(scene)
add_subdirectory(image)
add_subdirectory(gltf)
add_subdirectory(gpu)

# Everything, for the command line, the service, the tests and the benchmarks.
add_library(lucent_renderer INTERFACE)
target_link_libraries(lucent_renderer INTERFACE lucent_core lucent_model lucent_scene lucent_image lucent_gltf lucent_gpu)
