#pragma once
// Whether a bounding sphere can be seen by a camera: the sphere against the
// six planes of a Vulkan clip space (-w <= x, y <= w, 0 <= z <= w, reversed Z
// or not) taken from the view-projection (Gribb & Hartmann 2001). Passes use
// it to leave out draws that cannot land in their view.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace snell::render {

// False only when the sphere lies wholly outside one of the planes.
bool sphere_in_frustum(const glm::dmat4& view_proj, const glm::dvec3& centre, double radius);

} // namespace snell::render
