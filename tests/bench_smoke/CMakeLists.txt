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
  add_test(NAME bench.frame_help COMMAND ${EXPECT} 0 "--compare" -- $<TARGET_FILE:snell-bench-frame> --help)
  add_test(NAME bench.frame_smoke COMMAND ${EXPECT} 0 "water_surface" -- $<TARGET_FILE:snell-bench-frame>
           ${CMAKE_SOURCE_DIR}/scenes/default.json --sizes 64x36,128x72 --frames 1 --warmup 0
           --json ${CMAKE_CURRENT_BINARY_DIR}/frame.json)
  # A variant: its rows carry the overrides in the scene name; a bad override fails at once.
  add_test(NAME bench.frame_variant COMMAND ${EXPECT} 0 "default\\[render.msaa=4\\] +64x36 water_surface"
           -- $<TARGET_FILE:snell-bench-frame> ${CMAKE_SOURCE_DIR}/scenes/default.json --sizes 64x36 --frames 1
           --warmup 0 --set render.msaa=4)
  add_test(NAME bench.frame_variant_bad COMMAND ${EXPECT} 2 "render.msaa = 3 is out of range"
           -- $<TARGET_FILE:snell-bench-frame> --set render.msaa=3)
  # An override of an entry the scene has, where the floor pass has no scene to take it.
  add_test(NAME bench.frame_variant_entry COMMAND ${EXPECT} 0 "looking-through\\[objects.1.material.roughness=0.3\\] +64x36 objects_opaque"
           -- $<TARGET_FILE:snell-bench-frame> ${CMAKE_SOURCE_DIR}/scenes/looking-through.json --sizes 64x36 --frames 1
           --warmup 0 --set objects.1.material.roughness=0.3)
  add_test(NAME bench.frame_variant_missing_entry COMMAND ${EXPECT} 2 "looking-through.json.*index 5 out of range"
           -- $<TARGET_FILE:snell-bench-frame> ${CMAKE_SOURCE_DIR}/scenes/looking-through.json --sizes 64x36
           --set objects.5.radius=1)
  # A stored run that was a million times slower: nothing regressed, exit 0.
  add_test(NAME bench.frame_compare_faster COMMAND ${EXPECT} 0 "0 row.s. slower" -- $<TARGET_FILE:snell-bench-frame>
           ${CMAKE_SOURCE_DIR}/scenes/default.json --sizes 64x36 --frames 1 --warmup 0
           --compare ${CMAKE_CURRENT_SOURCE_DIR}/huge-ratios.json)
  # A stored run that was 1000x faster: the frame row is a regression, exit 1.
  add_test(NAME bench.frame_compare_regression COMMAND ${EXPECT} 1 "default 64x36 frame" -- $<TARGET_FILE:snell-bench-frame>
           ${CMAKE_SOURCE_DIR}/scenes/default.json --sizes 64x36 --frames 1 --warmup 0
           --compare ${CMAKE_CURRENT_SOURCE_DIR}/tiny-ratios.json)
  add_test(NAME bench.frame_compare_missing COMMAND ${EXPECT} 2 "no-such.json" -- $<TARGET_FILE:snell-bench-frame>
           --compare ${CMAKE_CURRENT_BINARY_DIR}/no-such.json)
  add_executable(snell_frame_compare_tests frame_compare_test.cpp ${CMAKE_SOURCE_DIR}/bench/frame_compare.cpp)
  target_include_directories(snell_frame_compare_tests PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(snell_frame_compare_tests PRIVATE nlohmann_json::nlohmann_json fmt::fmt GTest::gtest_main)
  gtest_discover_tests(snell_frame_compare_tests PROPERTIES LABELS "bench")
  set_tests_properties(bench.ocean_help bench.ocean_smoke bench.fft_help bench.fft_smoke bench.frame_help
                       bench.frame_smoke bench.frame_variant bench.frame_variant_bad bench.frame_variant_entry bench.frame_variant_missing_entry
                       bench.frame_compare_faster bench.frame_compare_regression bench.frame_compare_missing
                       PROPERTIES
                       LABELS "bench" ENVIRONMENT "XDG_RUNTIME_DIR=/tmp")
endif()
