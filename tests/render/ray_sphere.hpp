#pragma once
// The nearer positive hit of the ray o + t d (d unit) with a sphere, written
// out for the renderer tests' references.
#include <cmath>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace snell::test {

inline std::optional<double> hit_sphere(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& c, double r) {
  const glm::dvec3 oc = o - c;
  const double b = glm::dot(oc, d), q = glm::dot(oc, oc) - r * r, disc = b * b - q;
  if (disc < 0) return std::nullopt;
  const double t = -b - std::sqrt(disc);
  return t > 0 ? std::optional(t) : std::nullopt;
}

} // namespace snell::test
