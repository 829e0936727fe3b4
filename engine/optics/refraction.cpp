#include "engine/optics/refraction.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace snell::optics {

std::optional<glm::dvec3> refract(const glm::dvec3& incident, const glm::dvec3& normal, double eta) {
  const double cos_i = std::clamp(-glm::dot(incident, normal), -1.0, 1.0);
  const double cos_t2 = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
  if (cos_t2 < 0.0) return std::nullopt;
  return eta * incident + (eta * cos_i - std::sqrt(cos_t2)) * normal;
}

double critical_angle_deg(double n_inside, double n_outside) {
  return std::asin(std::clamp(n_outside / n_inside, 0.0, 1.0)) * 180.0 / std::numbers::pi;
}

double brewster_angle_deg(double n1, double n2) { return std::atan(n2 / n1) * 180.0 / std::numbers::pi; }

} // namespace snell::optics
