# snell_objects: the scene's objects as meshes and GPU material parameters.
add_library(snell_objects STATIC mesh.cpp material_params.cpp blend_order.cpp inner_distance.cpp)
target_link_libraries(snell_objects PUBLIC snell_scene snell_optics snell_shader_headers glm::glm)
