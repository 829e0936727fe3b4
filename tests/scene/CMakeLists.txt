add_executable(snell_scene_tests
  test_defaults.cpp
  test_fields.cpp
  test_errors.cpp
  test_files.cpp
  test_cli.cpp
  test_objects.cpp
  test_cube_update.cpp
  test_motion.cpp)
target_link_libraries(snell_scene_tests PRIVATE snell_scene GTest::gtest_main)
get_filename_component(_snell_repo "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
target_compile_definitions(snell_scene_tests PRIVATE "SNELL_REPO_DIR=\"${_snell_repo}\"")
gtest_discover_tests(snell_scene_tests)
