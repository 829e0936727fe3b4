# glTF: the loader against the Khronos validator's conformance corpus and the
# assimp / tinygltf sample models (shared assets), each file in a child
# process under 2 GiB and 10 s (tests/support/probe_process), and unit tests
# of the checked accessors on files written here.
add_executable(snell_gltf_tests test_gltf_corpus.cpp test_gltf_load.cpp)
target_link_libraries(snell_gltf_tests PRIVATE snell_gltf snell_probe_process nlohmann_json::nlohmann_json
  GTest::gtest_main)
target_compile_definitions(snell_gltf_tests PRIVATE SNELL_ASSETS_DIR_DEFAULT="${SNELL_ASSETS_DIR}"
  SNELL_GLTF_PROBE="$<TARGET_FILE:snell_gltf_probe>")
add_dependencies(snell_gltf_tests snell_gltf_probe)
gtest_discover_tests(snell_gltf_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS "gltf" TIMEOUT 300)
