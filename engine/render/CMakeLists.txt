# snell_render: the Vulkan executor of the render graph and the per-scene renderer.
add_library(snell_render STATIC
  ocean_cascades.cpp executor.cpp begin_rendering.cpp upload.cpp camera.cpp sky_model.cpp env_cube.cpp cube_face.cpp cube_camera.cpp cube_multiview.cpp dynamic_cubes.cpp frustum.cpp mirror.cpp screen_bounds.cpp optics_probe.cpp probe_dispatch.cpp material_probe.cpp water_views.cpp frame_uniforms.cpp renderer.cpp
  ocean.cpp ripples.cpp frame_submit.cpp scene_limits.cpp env_param.cpp view.cpp timed_submissions.cpp
  ibl.cpp objects_module.cpp objects_views.cpp objects_motion.cpp gltf_objects.cpp water_module.cpp)
target_link_libraries(snell_render PUBLIC snell_graph snell_vk snell_image snell_scene snell_water snell_objects snell_gltf snell_passes
  snell_shader_headers nlohmann_json::nlohmann_json glm::glm)
