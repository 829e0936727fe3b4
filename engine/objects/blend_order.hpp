#pragma once
// The orders objects are drawn in: blended ones back to front by view depth,
// opaque ones front to back by distance (the reverse of back_to_front).
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

namespace snell::objects {

// Indices into centres by decreasing distance from the eye; objects at the
// same distance keep the scene's order.
std::vector<size_t> back_to_front(const std::vector<glm::dvec3>& centres, const glm::dvec3& eye);

// Indices into centres by decreasing view depth, dot(centre - eye, forward)
// (forward: the view's unit direction); equal depths keep the scene's order.
// The blended objects' order: what a pixel sees behind a blended surface is
// what lies deeper along the view, not farther from the eye off to a side.
std::vector<size_t> back_to_front_by_depth(const std::vector<glm::dvec3>& centres, const glm::dvec3& eye,
                                           const glm::dvec3& forward);

} // namespace snell::objects
