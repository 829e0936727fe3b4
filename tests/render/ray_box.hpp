#pragma once
// Whether the ray o + t d (t >= 0) meets an axis-aligned box (the slab test),
// written out for the renderer tests' references.
#include <algorithm>

#include <glm/vec3.hpp>

namespace snell::test {

inline bool hits_box(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& centre, const glm::dvec3& half) {
  double lo = 0, hi = 1e30;
  for (int a = 0; a < 3; ++a) {
    const double t1 = (centre[a] - half[a] - o[a]) / d[a], t2 = (centre[a] + half[a] - o[a]) / d[a];
    lo = std::max(lo, std::min(t1, t2)), hi = std::min(hi, std::max(t1, t2));
  }
  return lo <= hi;
}

} // namespace snell::test
