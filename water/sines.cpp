#include "water/sines.hpp"

#include "water/constants.hpp"
#include "water/dispersion.hpp"
#include "water/phase.hpp"

#include <glm/geometric.hpp>

#include <cmath>

namespace snell::water {

WaveComponent make_wave(double amplitude_m, double wavelength_m, double direction_deg,
                        double steepness, double depth_m) {
  WaveComponent w;
  w.amplitude_m = amplitude_m;
  w.wavenumber = kTwoPi / wavelength_m;
  const double a = direction_deg * kPi / 180.0;
  w.direction = {std::cos(a), std::sin(a)};
  const double h = std::isfinite(depth_m) ? depth_m : 1e300;
  w.phase_rate = -dispersion_omega(w.wavenumber, h);
  w.steepness = steepness;
  return w;
}

double wave_phase(const WaveComponent& w, double x, double z, double t) {
  return w.wavenumber * (w.direction.x * x + w.direction.y * z) + reduce_phase(w.phase_rate, t);
}

double sines_height(const std::vector<WaveComponent>& waves, double x, double z, double t) {
  double h = 0.0;
  for (const auto& w : waves) h += w.amplitude_m * std::sin(wave_phase(w, x, z, t));
  return h;
}

glm::dvec2 sines_gradient(const std::vector<WaveComponent>& waves, double x, double z, double t) {
  glm::dvec2 g(0.0);
  for (const auto& w : waves) g += w.amplitude_m * w.wavenumber * std::cos(wave_phase(w, x, z, t)) * w.direction;
  return g;
}

glm::dvec3 sines_normal(const std::vector<WaveComponent>& waves, double x, double z, double t) {
  const glm::dvec2 g = sines_gradient(waves, x, z, t);
  return glm::normalize(glm::dvec3(-g.x, 1.0, -g.y));
}

} // namespace snell::water
