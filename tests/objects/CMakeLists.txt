# CPU: the analytic shapes' meshes, the object transform, the material parameters.
add_executable(snell_objects_tests mesh_test.cpp material_params_test.cpp blend_order_test.cpp inner_distance_test.cpp)
target_link_libraries(snell_objects_tests PRIVATE snell_objects GTest::gtest_main)
gtest_discover_tests(snell_objects_tests PROPERTIES LABELS "objects")
