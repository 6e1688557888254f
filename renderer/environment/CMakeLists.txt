# The environment on the CPU: equirectangular maps (the built-in studio, .hdr and .exr files)
# and what the lighting pass reads of them: irradiance SH, the GGX-prefiltered levels, and the
# split-sum BRDF table. The tables that depend on no request are computed at build time by
# make_builtin_tables, from the same sources, and compiled in (builtin_tables.h).
set(environment_math equirect_image.cpp studio_environment.cpp irradiance_sh.cpp specular_prefilter.cpp environment_lighting.cpp
                     brdf_lut.cpp)
add_executable(make_builtin_tables make_builtin_tables.cpp ${environment_math})
target_include_directories(make_builtin_tables PRIVATE ${PROJECT_SOURCE_DIR}/renderer)
target_link_libraries(make_builtin_tables PRIVATE TBB::tbb)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/builtin_tables.cpp
                   COMMAND make_builtin_tables ${CMAKE_CURRENT_BINARY_DIR}/builtin_tables.cpp
                   DEPENDS make_builtin_tables
                   COMMENT "Computing the BRDF table and the built-in studio's lighting")

add_library(lucent_environment STATIC ${environment_math} environment_file.cpp builtin_lighting.cpp
                                      ${CMAKE_CURRENT_BINARY_DIR}/builtin_tables.cpp)
target_link_libraries(lucent_environment PUBLIC lucent_image lucent_core PRIVATE TBB::tbb)
