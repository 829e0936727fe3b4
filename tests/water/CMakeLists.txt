add_executable(snell_water_tests
  test_spectrum.cpp
  test_spreading.cpp
  test_dispersion.cpp
  test_dft.cpp
  test_amplitudes.cpp
  test_ocean_reference.cpp
  test_gerstner.cpp
  test_gerstner_query.cpp
  test_ripples.cpp
  test_surface_march.cpp
  test_phase.cpp
  test_extremes.cpp
)
target_link_libraries(snell_water_tests PRIVATE snell_water GTest::gtest_main)
gtest_discover_tests(snell_water_tests DISCOVERY_TIMEOUT 60)
