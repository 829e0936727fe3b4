# The benchmarks are not timed tests; these only check that they still run
# (tiny sizes, one run) and answer --help, so they cannot rot unnoticed.
if(SNELL_BUILD_BENCH)
  set(EXPECT ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh)
  add_test(NAME bench.ocean_help COMMAND ${EXPECT} 0 "--sizes" -- $<TARGET_FILE:snell-bench-ocean> --help)
  add_test(NAME bench.ocean_smoke COMMAND ${EXPECT} 0 "ocean|spectrum" -- $<TARGET_FILE:snell-bench-ocean>
           --sizes 64 --runs 1 --warmup 0 --json ${CMAKE_CURRENT_BINARY_DIR}/ocean.json)
  add_test(NAME bench.fft_help COMMAND ${EXPECT} 0 "--json" -- $<TARGET_FILE:snell-bench-fft> --help)
  add_test(NAME bench.fft_smoke COMMAND ${EXPECT} 0 "64" -- $<TARGET_FILE:snell-bench-fft>
           --sizes 64 --runs 1 --warmup 0 --json ${CMAKE_CURRENT_BINARY_DIR}/fft.json)
  set_tests_properties(bench.ocean_help bench.ocean_smoke bench.fft_help bench.fft_smoke PROPERTIES
                       LABELS "bench" ENVIRONMENT "XDG_RUNTIME_DIR=/tmp")
endif()
