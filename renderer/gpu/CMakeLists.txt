add_library(lucent_gpu STATIC vulkan_context.cpp gpu_scene.cpp renderer.cpp process_settings.cpp)
target_compile_definitions(lucent_gpu PUBLIC VULKAN_HPP_NO_CONSTRUCTORS_DISABLED)
target_link_libraries(lucent_gpu PUBLIC Vulkan::Vulkan lucent_scene lucent_model lucent_image lucent_core
                      PRIVATE lucent_shaders Threads::Threads)
