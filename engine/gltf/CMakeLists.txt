# snell_gltf: glTF 2.0 models through tinygltf, every reference checked (engine/gltf/gltf_model.hpp).
add_library(snell_gltf STATIC gltf_load.cpp gltf_accessor.cpp gltf_geometry.cpp gltf_material.cpp)
target_link_libraries(snell_gltf PUBLIC snell_objects snell_image PRIVATE TinyGLTF::TinyGLTF)

# Loads one file and says whether it loaded (exit 0) or failed cleanly (exit 2):
# the conformance-corpus tests run it under memory and time limits.
add_executable(snell_gltf_probe gltf_probe_main.cpp)
target_link_libraries(snell_gltf_probe PRIVATE snell_gltf)
