add_executable(snell_grid_tests
  projected_grid_test.cpp
  projected_grid_gpu_test.cpp
  grid_mesh_test.cpp
)
target_link_libraries(snell_grid_tests PRIVATE snell_water GTest::gtest_main)
gtest_discover_tests(snell_grid_tests PROPERTIES LABELS grid)
