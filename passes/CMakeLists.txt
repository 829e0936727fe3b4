# passes/: one render-graph pass per file; each declares what it reads and writes.
add_library(snell_passes STATIC
  render_targets.cpp
  water_waves_pass.cpp
  ripples_pass.cpp
  ocean_spectrum_pass.cpp ocean_combine_pass.cpp
  background_pass.cpp
  water_surface_pass.cpp water_grid_pass.cpp
  surface_copy_pass.cpp
  capture_pass.cpp
  cube_face_copy_pass.cpp
  tonemap_pass.cpp
  floor_pass.cpp
  fft_pass.cpp
  env_prefilter_pass.cpp
  objects_pass.cpp
  glass_backdrop_pass.cpp
  mirror_mask_pass.cpp
  mirror_blur_pass.cpp
  blur_chain.cpp)
target_link_libraries(snell_passes PUBLIC snell_graph snell_vk snell_shaders snell_shaders_multiview snell_shader_headers snell_objects glm::glm)
