# snell_test_support: the validation-on Vulkan fixture every GPU test uses.
add_library(snell_test_support STATIC vulkan_fixture.cpp)
target_link_libraries(snell_test_support PUBLIC snell_vk GTest::gtest)
target_compile_definitions(snell_test_support PRIVATE SNELL_TEST_ASSETS_DIR="${SNELL_ASSETS_DIR}")

# Runs a probe executable on one file under memory and time limits (the corpus tests).
add_library(snell_probe_process STATIC probe_process.cpp)
target_include_directories(snell_probe_process PUBLIC ${CMAKE_SOURCE_DIR})
