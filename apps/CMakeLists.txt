# apps/: the `snell` command-line program and the desktop demo.
add_executable(snell snell/main.cpp snell/render_command.cpp snell/info_commands.cpp
  snell/water_command.cpp snell/reference_command.cpp
  snell/report/report_command.cpp snell/report/report_measure.cpp snell/report/report_output.cpp
  snell/report/report_pareto.cpp snell/report/fresnel_family.cpp snell/report/refraction_family.cpp snell/report/screen_refraction_family.cpp
  snell/report/planar_reflection_family.cpp snell/report/cube_map_family.cpp snell/report/fft_family.cpp
  snell/report/environment_family.cpp snell/report/grid_family.cpp snell/report/stiff_fft_families.cpp
  snell/report/gerstner_query_family.cpp
  snell/report/optics_edges_family.cpp
  snell/report/phase_time_family.cpp
  snell/report/ripples_family.cpp)
target_link_libraries(snell PRIVATE snell_render snell_trace snell_optics snell_objects snell_water snell_scene snell_image fmt::fmt)
target_compile_definitions(snell PRIVATE SNELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(snell PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# snell-demo: the scene live in a GLFW window (apps/demo/).
if(SNELL_BUILD_DEMO)
  find_package(glfw3 REQUIRED)
  add_executable(snell-demo demo/main.cpp demo/demo_app.cpp demo/glfw_window.cpp demo/surface.cpp
    demo/swapchain.cpp demo/fly_camera.cpp demo/pass_stats.cpp)
  target_link_libraries(snell-demo PRIVATE snell_render snell_scene glfw fmt::fmt)
  target_compile_definitions(snell-demo PRIVATE SNELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(snell-demo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()
