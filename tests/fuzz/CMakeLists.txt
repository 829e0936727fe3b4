# Fuzz harnesses, one per loader of untrusted input (scene JSON + --set, EXR, glTF).
# Normal build: each harness with replay_main.cpp, run by ctest over its seed
# corpus and the crashes kept in regressions/<loader>/ (a regression check in
# seconds). SNELL_FUZZ=ON with clang (scripts/run-fuzz.sh): the same harnesses
# linked with libFuzzer, ASan and UBSan.
set(SNELL_FUZZ_LOADERS scene exr gltf)
set(SNELL_FUZZ_LIBS_scene snell_scene)
set(SNELL_FUZZ_LIBS_exr snell_image)
set(SNELL_FUZZ_LIBS_gltf snell_gltf)
foreach(loader ${SNELL_FUZZ_LOADERS})
  if(SNELL_FUZZ)
    add_executable(fuzz_${loader} fuzz_${loader}.cpp)
    target_link_options(fuzz_${loader} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${loader} fuzz_${loader}.cpp replay_main.cpp)
  endif()
  target_link_libraries(fuzz_${loader} PRIVATE ${SNELL_FUZZ_LIBS_${loader}})
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${loader})
endforeach()
if(NOT SNELL_FUZZ)
  add_test(NAME fuzz.scene_regressions COMMAND fuzz_scene ${CMAKE_SOURCE_DIR}/scenes
           ${CMAKE_CURRENT_SOURCE_DIR}/seeds/scene ${CMAKE_CURRENT_SOURCE_DIR}/regressions/scene)
  add_test(NAME fuzz.exr_regressions COMMAND fuzz_exr ${CMAKE_SOURCE_DIR}/tests/golden
           ${CMAKE_CURRENT_SOURCE_DIR}/regressions/exr)
  # glTF: the regressions found, and the shared corpora when present (read in place).
  set(_gltf_inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/gltf)
  foreach(d gltf-validator gltf-samples)
    if(EXISTS ${SNELL_ASSETS_DIR}/${d})
      list(APPEND _gltf_inputs ${SNELL_ASSETS_DIR}/${d})
    endif()
  endforeach()
  add_test(NAME fuzz.gltf_regressions COMMAND fuzz_gltf ${_gltf_inputs})
  set_tests_properties(fuzz.scene_regressions fuzz.exr_regressions fuzz.gltf_regressions PROPERTIES LABELS fuzz)
endif()
