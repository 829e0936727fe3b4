# snell_gltf: glTF 2.0 models through tinygltf, every reference checked (engine/gltf/gltf_model.hpp).
# tinygltf's implementation is compiled in (tinygltf_impl.cpp: instrumented by
# the sanitizer and fuzzing builds); find_package(TinyGLTF) checks the package.
add_library(snell_gltf STATIC gltf_load.cpp gltf_accessor.cpp gltf_geometry.cpp gltf_material.cpp tinygltf_impl.cpp)
target_link_libraries(snell_gltf PUBLIC snell_objects snell_image PRIVATE nlohmann_json::nlohmann_json)
get_target_property(_tinygltf_include TinyGLTF::TinyGLTF INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(snell_gltf SYSTEM PRIVATE ${_tinygltf_include})
# Every file including tiny_gltf.h must agree on these (the class's defaults name the stb callbacks).
target_compile_definitions(snell_gltf PRIVATE TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE)

# Loads one file and says whether it loaded (exit 0) or failed cleanly (exit 2):
# the conformance-corpus tests run it under memory and time limits.
add_executable(snell_gltf_probe gltf_probe_main.cpp)
target_link_libraries(snell_gltf_probe PRIVATE snell_gltf)
