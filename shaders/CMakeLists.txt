# shaders/: GLSL compiled to SPIR-V at build time and embedded (cmake/SnellShaders.cmake).
file(GLOB SNELL_SHADER_HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/shared/*.h ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
set(SNELL_SHADER_HEADERS ${SNELL_SHADER_HEADERS})
snell_add_shaders(TARGET snell_shaders SOURCES
  water_waves.comp
  ocean_spectrum.comp ocean_combine.comp
  fullscreen.vert background.frag
  water_surface.vert water_surface.frag water_grid.comp
  tonemap.frag
  floor.frag
  fft_rows.comp fft_cols.comp
  fft_rows_1f.comp fft_cols_1f.comp
  env_prefilter.comp
  object.vert object_inner.vert object.frag
  glass_backdrop.frag stencil_mark.frag mirror_blur_base.frag
  optics_probe.comp material_probe.comp
  ripples_rest.comp ripples_rhs.comp ripples_rows.comp ripples_cols.comp ripples_surface.comp)
# A dynamic cube's six faces in one multiview pass (engine/render/cube_multiview.hpp):
# the view constants are one per view, indexed by gl_ViewIndex (view_block.glsl).
snell_add_shaders(TARGET snell_shaders_multiview VARIANT multiview DEFINES SNELL_MULTIVIEW SOURCES
  background.frag object.vert object.frag)
add_library(snell_shader_headers INTERFACE)
target_include_directories(snell_shader_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
