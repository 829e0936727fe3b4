#include "water/gerstner.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <cmath>

namespace snell::water {

SteepnessLimit limit_steepness(std::vector<WaveComponent> waves) {
  SteepnessLimit out;
  double sum = 0.0;
  for (const auto& w : waves) sum += std::abs(w.steepness) * w.wavenumber * std::abs(w.amplitude_m);
  out.requested = sum;
  if (sum > 1.0) {
    out.scale = 1.0 / sum;
    for (auto& w : waves) w.steepness *= out.scale;
    out.warning = fmt::format(
        "water: Gerstner steepness sum(Q w A) = {:.4g} exceeds 1 (the surface would loop); "
        "every Q scaled by {:.4g}",
        sum, out.scale);
  }
  out.waves = std::move(waves);
  return out;
}

GerstnerPoint gerstner_eval(const std::vector<WaveComponent>& waves, double x, double z, double t) {
  glm::dvec3 p(x, 0.0, z);
  glm::dvec3 tx(1.0, 0.0, 0.0), tz(0.0, 0.0, 1.0);
  for (const auto& w : waves) {
    const double th = wave_phase(w, x, z, t);
    const double s = std::sin(th), c = std::cos(th);
    const double qa = w.steepness * w.amplitude_m;
    const double dx = w.direction.x, dz = w.direction.y;
    const double wa = w.wavenumber * w.amplitude_m;
    const double qwa = w.steepness * wa;
    p += glm::dvec3(qa * dx * c, w.amplitude_m * s, qa * dz * c);
    tx += glm::dvec3(-qwa * dx * dx * s, wa * dx * c, -qwa * dx * dz * s);
    tz += glm::dvec3(-qwa * dx * dz * s, wa * dz * c, -qwa * dz * dz * s);
  }
  GerstnerPoint g;
  g.position = p;
  g.tangent_x = tx;
  g.tangent_z = tz;
  g.normal = glm::normalize(glm::cross(tz, tx));
  g.jacobian = tx.x * tz.z - tz.x * tx.z;
  return g;
}

glm::dvec3 gerstner_normal_finch(const std::vector<WaveComponent>& waves, double x, double z,
                                 double t) {
  glm::dvec3 n(0.0, 1.0, 0.0);
  for (const auto& w : waves) {
    const double th = wave_phase(w, x, z, t);
    const double wa = w.wavenumber * w.amplitude_m;
    n.x -= w.direction.x * wa * std::cos(th);
    n.z -= w.direction.y * wa * std::cos(th);
    n.y -= w.steepness * wa * std::sin(th);
  }
  return glm::normalize(n);
}

} // namespace snell::water
