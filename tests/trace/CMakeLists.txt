# The reference ray tracer (engine/trace) against closed forms, on the CPU.
add_executable(snell_trace_tests reference_tracer_test.cpp)
target_link_libraries(snell_trace_tests PRIVATE snell_trace GTest::gtest_main)
target_compile_definitions(snell_trace_tests PRIVATE SNELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(snell_trace_tests PROPERTIES LABELS "trace")
