# Tests for snell_image (engine/image).
add_executable(exr_probe exr_probe.cpp)
target_link_libraries(exr_probe PRIVATE snell_image)

add_executable(snell_image_tests
  test_envmap_dirs.cpp
  test_envmap_orientation.cpp
  test_exr_damaged.cpp
  test_exr_io.cpp
  test_tonemap.cpp
  test_ldr_read.cpp
  test_mip_chain.cpp
  test_image_error.cpp)
target_link_libraries(snell_image_tests PRIVATE snell_image snell_probe_process JPEG::JPEG GTest::gtest_main)
target_compile_definitions(snell_image_tests PRIVATE
  SNELL_ASSETS_DIR_DEFAULT="${SNELL_ASSETS_DIR}"
  SNELL_EXR_PROBE="$<TARGET_FILE:exr_probe>")
add_dependencies(snell_image_tests exr_probe)
gtest_discover_tests(snell_image_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)
