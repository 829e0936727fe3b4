#include "engine/render/frustum.hpp"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

namespace snell::render {

bool sphere_in_frustum(const glm::dmat4& m, const glm::dvec3& centre, double radius) {
  // Row i of m (glm is column-major).
  const auto row = [&](int i) { return glm::dvec4(m[0][i], m[1][i], m[2][i], m[3][i]); };
  const glm::dvec4 x = row(0), y = row(1), z = row(2), w = row(3);
  const glm::dvec4 planes[6] = {w + x, w - x, w + y, w - y, z, w - z};
  for (const glm::dvec4& p : planes) {
    const double len = glm::length(glm::dvec3(p));
    if (len == 0.0) continue;  // degenerate: says nothing
    if (glm::dot(glm::dvec3(p), centre) + p.w < -radius * len) return false;
  }
  return true;
}

} // namespace snell::render
