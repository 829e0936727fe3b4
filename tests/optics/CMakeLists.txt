add_executable(snell_optics_tests fresnel_test.cpp metals_test.cpp refraction_test.cpp)
target_link_libraries(snell_optics_tests PRIVATE snell_optics GTest::gtest_main)
gtest_discover_tests(snell_optics_tests PROPERTIES LABELS "optics")
