# The soak run's short version (200 frames) for CI; scripts/soak.sh 2000 is the full one.
# Not in sanitized builds: ASan's allocator keeps freed memory (its quarantine,
# the driver's allocations too), so the resident set there says nothing of ours.
if(NOT SNELL_SANITIZE)
  add_test(NAME soak.render_and_demo_200 COMMAND ${CMAKE_SOURCE_DIR}/scripts/soak.sh 200 ${CMAKE_BINARY_DIR})
  # COST: one of the longest (45-50 s), started early under ctest -j (see cli.report_quick).
  set_tests_properties(soak.render_and_demo_200 PROPERTIES LABELS soak ENVIRONMENT XDG_RUNTIME_DIR=/tmp TIMEOUT 300
                       COST 50)
endif()
