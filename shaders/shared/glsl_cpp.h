// Lets one header declare structs for both GLSL and C++ (std140/std430
// layouts: use only vec4/mat4/ivec4 and scalars in groups of four).
#ifndef SNELL_GLSL_CPP_H
#define SNELL_GLSL_CPP_H
#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace snell::gpu {
using vec2 = glm::vec2;
using vec4 = glm::vec4;
using ivec4 = glm::ivec4;
using uvec4 = glm::uvec4;
using mat4 = glm::mat4;
using uint = uint32_t;
} // namespace snell::gpu
#endif
#endif
