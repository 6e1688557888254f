# lucent_embed_shaders(TARGET name SOURCES a.vert b.comp ... [VARIANTS b.comp=DEFINE ...]):
# compiles each GLSL file to SPIR-V with glslangValidator and emits a header
# `shaders/<file>_<stage>.h` holding it as `const uint32_t <file>_<stage>[]`, so no shader
# file is read at run time. A variant `b.comp=DEFINE` compiles b.comp again with DEFINE
# defined, as `shaders/<file>_<define>_<stage>.h` (the define in lower case).
function(lucent_embed_shaders)
  cmake_parse_arguments(ARG "" "TARGET" "SOURCES;VARIANTS;DEPENDS" ${ARGN})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/include/shaders)
  file(MAKE_DIRECTORY ${out_dir})
  set(headers)
  foreach(entry ${ARG_SOURCES} ${ARG_VARIANTS})
    string(REPLACE "=" ";" parts ${entry})
    list(GET parts 0 src)
    get_filename_component(name ${src} NAME_WE)
    get_filename_component(ext ${src} LAST_EXT)
    string(SUBSTRING ${ext} 1 -1 stage)
    set(defines)
    list(LENGTH parts part_count)
    if(part_count EQUAL 2)
      list(GET parts 1 define)
      string(TOLOWER ${define} suffix)
      set(name ${name}_${suffix})
      set(defines -D${define})
    endif()
    set(var ${name}_${stage})
    set(header ${out_dir}/${var}.h)
    add_custom_command(
      OUTPUT ${header}
      COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.2 --quiet ${defines}
              --vn ${var} -o ${header} ${CMAKE_CURRENT_SOURCE_DIR}/${src}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${src} ${ARG_DEPENDS}
      COMMENT "glslang: ${entry}"
      VERBATIM)
    list(APPEND headers ${header})
  endforeach()
  add_custom_target(${ARG_TARGET}_spirv DEPENDS ${headers})
  add_library(${ARG_TARGET} INTERFACE)
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_spirv)
  target_include_directories(${ARG_TARGET} INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/include)
endfunction()
