# snell-demo smoke test: 5 frames under a virtual X server (Xvfb) on lavapipe,
# with validation on (the demo exits 3 on any validation message).
if(TARGET snell-demo)
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    add_test(NAME demo_runs_under_xvfb
      COMMAND ${XVFB_RUN} -a $<TARGET_FILE:snell-demo> --frames 5 --validate --size 320x180)
    set_tests_properties(demo_runs_under_xvfb PROPERTIES ENVIRONMENT XDG_RUNTIME_DIR=/tmp TIMEOUT 120)
  else()
    message(STATUS "tests/demo: xvfb-run not found, demo_runs_under_xvfb not registered")
  endif()
endif()
