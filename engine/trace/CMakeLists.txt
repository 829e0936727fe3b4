# snell_trace: the reference ray tracer (techniques.refraction reference), double precision, no Vulkan.
add_library(snell_trace STATIC trace_scene.cpp reference_tracer.cpp)
target_link_libraries(snell_trace PUBLIC snell_render snell_objects snell_optics snell_scene glm::glm)
