#pragma once
// The order blended objects are drawn in: back to front from the eye.
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

namespace snell::objects {

// Indices into centres by decreasing distance from the eye; objects at the
// same distance keep the scene's order.
std::vector<size_t> back_to_front(const std::vector<glm::dvec3>& centres, const glm::dvec3& eye);

} // namespace snell::objects
