#include "engine/render/cube_face.hpp"

#include <cmath>

namespace snell::render {

CubeCoord vulkan_cube_face(const glm::dvec3& r) {
  const double ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
  double sc = 0, tc = 0, rc = 0;
  CubeCoord c;
  if (ax >= ay && ax >= az) {
    c.face = r.x >= 0 ? 0 : 1;
    sc = r.x >= 0 ? -r.z : r.z;
    tc = -r.y;
    rc = ax;
  } else if (ay >= az) {
    c.face = r.y >= 0 ? 2 : 3;
    sc = r.x;
    tc = r.y >= 0 ? r.z : -r.z;
    rc = ay;
  } else {
    c.face = r.z >= 0 ? 4 : 5;
    sc = r.z >= 0 ? r.x : -r.x;
    tc = -r.y;
    rc = az;
  }
  if (rc > 0) {
    c.s = 0.5 * (sc / rc) + 0.5;
    c.t = 0.5 * (tc / rc) + 0.5;
  }
  return c;
}

} // namespace snell::render
