# snell-demo smoke tests under a virtual X server (Xvfb) on lavapipe, with
# validation on (the demo exits 3 on any validation message).
if(TARGET snell-demo)
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    # Each test starts its search for a free display at a number of its own:
    # two `xvfb-run -a` started at once both find :99 free, and one of them
    # fails to start its server (seen under ctest -j2).
    set(SNELL_XVFB_DISPLAY 140)
    macro(next_xvfb)
      math(EXPR SNELL_XVFB_DISPLAY "${SNELL_XVFB_DISPLAY} + 10")
      set(XVFB ${XVFB_RUN} -a -n ${SNELL_XVFB_DISPLAY})
    endmacro()
    next_xvfb()
    add_test(NAME demo_runs_under_xvfb
      COMMAND ${XVFB} $<TARGET_FILE:snell-demo> --frames 5 --validate --size 320x180)
    set_tests_properties(demo_runs_under_xvfb PROPERTIES ENVIRONMENT XDG_RUNTIME_DIR=/tmp TIMEOUT 120)
    # The run-time toggles, through the key handler: F (techniques.fresnel),
    # M (render.msaa), P (environment.parameterization), 3 (water.model fft),
    # one per frame; each rebuilds the renderer validation-clean.
    next_xvfb()
    add_test(NAME demo_toggles_under_xvfb
      COMMAND ${XVFB} $<TARGET_FILE:snell-demo> --frames 10 --validate --size 160x90 --press FMP3)
    set_tests_properties(demo_toggles_under_xvfb PROPERTIES ENVIRONMENT XDG_RUNTIME_DIR=/tmp TIMEOUT 120
      PASS_REGULAR_EXPRESSION "fft, fresnel exact, msaa 4, reflections sphere, refraction single \\| 10 frame")
    # The objects scenes load and toggle too (harbor: Fresnel, MSAA, parameterization, refraction).
    next_xvfb()
    add_test(NAME demo_harbor_toggles_under_xvfb
      COMMAND ${XVFB} $<TARGET_FILE:snell-demo> ${CMAKE_SOURCE_DIR}/scenes/harbor.json --frames 7 --validate
              --size 160x90 --press FMPG)
    set_tests_properties(demo_harbor_toggles_under_xvfb PROPERTIES ENVIRONMENT XDG_RUNTIME_DIR=/tmp TIMEOUT 120
      PASS_REGULAR_EXPRESSION "fresnel exact, msaa 4, reflections sphere, refraction double \\| 7 frame")
    # The cube maps' policy cycles through every value and back, the balls' cubes rebuilt each time.
    next_xvfb()
    add_test(NAME demo_cube_maps_toggles_under_xvfb
      COMMAND ${XVFB} $<TARGET_FILE:snell-demo> ${CMAKE_SOURCE_DIR}/scenes/cube-maps.json --frames 7 --validate
              --size 160x90 --press CCCCC)
    set_tests_properties(demo_cube_maps_toggles_under_xvfb PROPERTIES ENVIRONMENT XDG_RUNTIME_DIR=/tmp TIMEOUT 120
      PASS_REGULAR_EXPRESSION "refraction single, cube maps faces-per-frame:2 \\| 7 frame")
    # The objects issue's scenes (exit 0, validation-clean: expect.sh checks
    # the code too). Metals: F, M (1 -> 4) and P. glTF models: F, P, G.
    # Transparency: M cannot drop to one sample, because its foliage is
    # drawn by alpha-to-coverage; the demo says so and stays on 4.
    function(demo_scene_test scene keys regex)
      next_xvfb()
      set(SNELL_XVFB_DISPLAY ${SNELL_XVFB_DISPLAY} PARENT_SCOPE)
      add_test(NAME demo_${scene}_toggles_under_xvfb
        COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh 0 "${regex}" --
                ${XVFB} $<TARGET_FILE:snell-demo> ${CMAKE_SOURCE_DIR}/scenes/${scene}.json --frames 5 --validate
                --size 160x90 --press ${keys})
      set_tests_properties(demo_${scene}_toggles_under_xvfb PROPERTIES
        ENVIRONMENT "XDG_RUNTIME_DIR=/tmp;EXPECT_TIMEOUT=110" TIMEOUT 120)
    endfunction()
    demo_scene_test(metals FMP "fresnel exact, msaa 4, reflections sphere, refraction single [|] 5 frame")
    demo_scene_test(gltf-models FPG "fresnel exact, msaa 1, reflections sphere, refraction double [|] 5 frame")
    demo_scene_test(transparency MFP "cannot switch to render.msaa 1: .*alpha_to_coverage needs render.msaa = 4")
  else()
    message(STATUS "tests/demo: xvfb-run not found, demo_runs_under_xvfb not registered")
  endif()
  # Bad input before any window: exit 2 naming the flag and the key.
  add_test(NAME demo_press_bad_key COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh 2 "--press 'FX': 'X' is not a key"
           -- $<TARGET_FILE:snell-demo> --press FX)
endif()
