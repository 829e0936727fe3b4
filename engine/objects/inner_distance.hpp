#pragma once
// d_N of Wyman's image-space double refraction ("An Approximate Image-Space
// Approach for Interactive Refraction", SIGGRAPH 2005): for each vertex of a
// closed mesh, the distance through the mesh along its inward normal to the
// far side, in world space. Found by casting a ray from each vertex along
// -normal against the mesh's own triangles (Moller-Trumbore), once per scene.
#include "engine/objects/mesh.hpp"

#include <cstdint>
#include <vector>

namespace snell::objects {

// One distance per vertex (m). `model` takes the mesh to the world. A vertex
// whose ray meets no triangle (an open mesh) gets the diagonal of the mesh's
// bounding box; so does every vertex when vertices x triangles exceeds `budget`.
std::vector<float> inner_distances(const Mesh& mesh, const glm::mat4& model, uint64_t budget = 200'000'000);

} // namespace snell::objects
