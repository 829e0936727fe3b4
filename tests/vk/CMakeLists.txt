add_executable(snell_vk_tests validation_test.cpp)
target_link_libraries(snell_vk_tests PRIVATE snell_render snell_test_support GTest::gtest_main)
gtest_discover_tests(snell_vk_tests PROPERTIES LABELS "gpu;vk" ENVIRONMENT "XDG_RUNTIME_DIR=/tmp" DISCOVERY_TIMEOUT 60)
