#pragma once
// Which face of a Vulkan cube map a direction samples, and where on it: the
// Vulkan specification's table ("Cube Map Face Selection and
// Transformations"): the major axis picks the layer, then
//   s = (sc / |rc| + 1) / 2,  t = (tc / |rc| + 1) / 2
// with sc, tc and their signs per face. vulkan_cube_direction (env_cube.hpp)
// is its inverse. Ties between axes, which the specification leaves to the
// implementation, go to x, then y, then z.
//
// The seed lecture's worked example (0.287, -0.944, 0.164) selects -Y with
// s = 0.652 as written there; its t = 0.587 drops a sign: the table gives
// t = (-0.164 / 0.944 + 1) / 2 = 0.413.
#include <cstdint>

#include <glm/vec3.hpp>

namespace snell::render {

struct CubeCoord {
  uint32_t face = 0;  // layer: 0 +X, 1 -X, 2 +Y, 3 -Y, 4 +Z, 5 -Z
  double s = 0.5, t = 0.5;
};

// dir need not be normalised; the zero vector gives face 0 at its centre.
CubeCoord vulkan_cube_face(const glm::dvec3& dir);

} // namespace snell::render
