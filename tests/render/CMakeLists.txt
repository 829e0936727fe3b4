# GPU tests of the renderer (lavapipe in CI), validation + sync validation on.
add_executable(snell_render_tests renderer_test.cpp env_param_gpu_test.cpp msaa_test.cpp waves_gpu_test.cpp environment_gpu_test.cpp golden_test.cpp
  shading_test.cpp camera_test.cpp water_grid_gpu_test.cpp tonemap_gpu_test.cpp sky_model_test.cpp
  prefilter_gpu_test.cpp objects_gpu_test.cpp transparency_gpu_test.cpp gltf_gpu_test.cpp cube_face_gpu_test.cpp
  water_views_gpu_test.cpp glass_gpu_test.cpp dynamic_cubes_gpu_test.cpp sampler_array_gpu_test.cpp
  foam_gpu_test.cpp screen_refraction_gpu_test.cpp planar_mirror_gpu_test.cpp fog_gpu_test.cpp
  fuzzy_gpu_test.cpp render_pass_gpu_test.cpp rough_mirror_gpu_test.cpp frosted_glass_gpu_test.cpp
  optics_edges_gpu_test.cpp ripples_gpu_test.cpp motion_gpu_test.cpp material_probe_gpu_test.cpp cube_multiview_gpu_test.cpp)
# Probes only the tests use.
snell_add_shaders(TARGET snell_test_shaders SOURCES shaders/cube_probe.comp shaders/array_probe.comp shaders/two_targets.frag)
target_link_libraries(snell_render_tests PRIVATE snell_render snell_trace snell_optics snell_gltf snell_test_support snell_test_shaders OpenEXR::OpenEXR GTest::gtest_main)
target_compile_definitions(snell_render_tests PRIVATE SNELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(snell_render_tests PROPERTIES LABELS "gpu;render" ENVIRONMENT "XDG_RUNTIME_DIR=/tmp"
                     DISCOVERY_TIMEOUT 60)
add_custom_target(update-golden
  COMMAND ${CMAKE_COMMAND} -E env SNELL_UPDATE_GOLDEN=1 $<TARGET_FILE:snell_render_tests> --gtest_filter=GoldenTest.*
  DEPENDS snell_render_tests
  COMMENT "Regenerating golden images for this device in tests/golden/")
# The profiling sum rule compares wall clocks: its tests run alone (RUN_SERIAL),
# so that a parallel test does not load one timing mode only.
add_executable(snell_profile_tests profile_test.cpp)
target_link_libraries(snell_profile_tests PRIVATE snell_render snell_test_support GTest::gtest_main)
target_compile_definitions(snell_profile_tests PRIVATE SNELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(snell_profile_tests PROPERTIES LABELS "gpu;render" ENVIRONMENT "XDG_RUNTIME_DIR=/tmp"
                     RUN_SERIAL TRUE DISCOVERY_TIMEOUT 60)

# CPU only: the environment parameterizations' direction <-> texel maps.
add_executable(snell_env_param_tests env_param_test.cpp ibl_test.cpp gltf_camera_test.cpp cube_face_test.cpp cube_camera_test.cpp frustum_test.cpp mirror_test.cpp screen_bounds_test.cpp)
target_link_libraries(snell_env_param_tests PRIVATE snell_render GTest::gtest_main)
target_compile_definitions(snell_env_param_tests PRIVATE SNELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(snell_env_param_tests PROPERTIES LABELS "render")
