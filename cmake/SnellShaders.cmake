# snell_add_shaders(TARGET name SOURCES a.comp b.frag ...)
# Compiles GLSL to SPIR-V (Vulkan 1.3) at build time and embeds each module as a
# uint32_t array in a generated header <shaders/NAME_STAGE.spv.h>, symbol
# snell_spv_NAME_STAGE, so the binaries need no shader files at run time.
# With VARIANT v and DEFINES A B ..., each module is compiled with -DA -DB ...
# into <shaders/NAME_v.STAGE.spv.h>, symbol snell_spv_NAME_v_STAGE (object.frag,
# VARIANT multiview: snell_spv_object_multiview_frag).
function(snell_add_shaders)
  cmake_parse_arguments(S "" "TARGET;VARIANT" "SOURCES;DEFINES" ${ARGN})
  set(gen_dir "${CMAKE_BINARY_DIR}/generated")
  set(headers)
  set(defines)
  foreach(d ${S_DEFINES})
    list(APPEND defines "-D${d}")
  endforeach()
  foreach(src ${S_SOURCES})
    get_filename_component(abs "${src}" ABSOLUTE)
    get_filename_component(fname "${src}" NAME)
    if(S_VARIANT)
      get_filename_component(stem "${src}" NAME_WE)
      get_filename_component(ext "${src}" LAST_EXT)
      set(fname "${stem}_${S_VARIANT}${ext}")
    endif()
    string(REPLACE "." "_" sym "${fname}")
    set(out "${gen_dir}/shaders/${fname}.spv.h")
    add_custom_command(
      OUTPUT "${out}"
      COMMAND ${CMAKE_COMMAND} -E make_directory "${gen_dir}/shaders"
      COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 -I${CMAKE_SOURCE_DIR}/shaders ${defines}
              --vn snell_spv_${sym} -o "${out}" "${abs}"
      DEPENDS "${abs}" ${SNELL_SHADER_HEADERS}
      IMPLICIT_DEPENDS CXX "${abs}"
      COMMENT "glslang ${fname}"
      VERBATIM)
    list(APPEND headers "${out}")
  endforeach()
  add_custom_target(${S_TARGET}_spv DEPENDS ${headers})
  add_library(${S_TARGET} INTERFACE)
  add_dependencies(${S_TARGET} ${S_TARGET}_spv)
  target_include_directories(${S_TARGET} INTERFACE "${gen_dir}")
endfunction()
