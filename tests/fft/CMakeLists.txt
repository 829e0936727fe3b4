# snell_fft_tests: the GPU 2D FFT (passes/fft_pass) against water/'s double-precision FFT.
add_executable(snell_fft_tests fft_gpu_run.cpp test_fft_accuracy.cpp test_fft_errors.cpp)
target_link_libraries(snell_fft_tests PRIVATE snell_passes snell_render snell_water snell_test_support GTest::gtest_main)
gtest_discover_tests(snell_fft_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT XDG_RUNTIME_DIR=/tmp)
