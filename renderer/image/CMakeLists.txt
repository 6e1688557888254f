add_library(lucent_image STATIC image_format.cpp image_output.cpp png_encoder.cpp image_codec.cpp texture_decode.cpp mip_chain.cpp webp_encoder.cpp)
target_link_libraries(lucent_image PUBLIC lucent_core PRIVATE PkgConfig::SPNG PkgConfig::JPEG PkgConfig::WEBP PkgConfig::WEBPMUX ${CMAKE_DL_LIBS})

# OpenImageIO, in a module loaded on the first image written (image_codec.h says why).
add_library(lucent_image_codec MODULE image_codec_module.cpp)
target_include_directories(lucent_image_codec PRIVATE ${PROJECT_SOURCE_DIR}/renderer)
target_link_libraries(lucent_image_codec PRIVATE PkgConfig::OIIO)
set_target_properties(lucent_image_codec PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
target_compile_definitions(lucent_image PRIVATE LUCENT_IMAGE_CODEC_BUILD_PATH="$<TARGET_FILE:lucent_image_codec>")
add_dependencies(lucent_image lucent_image_codec)
