add_executable(snell_graph_tests
  access_test.cpp
  order_cull_test.cpp
  barriers_test.cpp
  history_import_test.cpp
  errors_test.cpp
  pooling_test.cpp
  render_pass_test.cpp
  cube_history_test.cpp
)
target_link_libraries(snell_graph_tests PRIVATE snell_graph GTest::gtest_main)
gtest_discover_tests(snell_graph_tests PROPERTIES LABELS graph)
