# The schema is compiled in: schemas/scene.schema.json is the one source of truth.
file(READ ${PROJECT_SOURCE_DIR}/schemas/scene.schema.json LUCENT_SCENE_SCHEMA)
configure_file(scene_schema.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/scene_schema.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/schemas/scene.schema.json)

add_library(lucent_scene STATIC scene_description.cpp ${CMAKE_CURRENT_BINARY_DIR}/scene_schema.cpp resolved_scene.cpp)
target_link_libraries(lucent_scene PUBLIC lucent_image lucent_model lucent_core)
