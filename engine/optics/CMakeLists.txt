# snell_optics: CPU references for optics (Fresnel, metals), double precision, no Vulkan.
add_library(snell_optics STATIC fresnel.cpp metals.cpp refraction.cpp)
target_link_libraries(snell_optics PUBLIC snell_base glm::glm)
