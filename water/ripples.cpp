#include "water/ripples.hpp"

#include <algorithm>
#include <cmath>

namespace snell::water {

double explicit_limit_s(const RippleParams& p) { return p.dx() / (p.speed_mps * std::sqrt(2.0)); }

RippleStep ripple_step(const RippleParams& p, double dt) {
  RippleStep s;
  s.dt = dt;
  const double courant = p.speed_mps * dt / p.dx();
  s.courant2 = courant * courant;
  s.gamma_dt = p.damping * dt;
  s.inv_beta = 1.0 / (1.0 + 0.5 * s.gamma_dt);
  s.a = 0.25 * s.courant2 * s.inv_beta;
  return s;
}

double sponge_factor(const RippleParams& p, int i, double dt) {
  const int w = p.sponge_cells;
  const int d = std::min(i, p.n - 1 - i);
  if (w <= 0 || d >= w) return 1.0;
  const double ramp = 1.0 - double(d) / w;
  const double gamma_s = kSpongeStrength * p.speed_mps / (w * p.dx());
  return std::exp(-gamma_s * ramp * ramp * dt);
}

std::vector<glm::vec4> ripple_line_table(const RippleParams& p, const RippleStep& s) {
  std::vector<glm::vec4> t(size_t(p.n));
  const double diag = 1.0 + 2.0 * s.a;
  double c_prev = 0.0;
  for (int i = 0; i < p.n; ++i) {
    const double m = diag + s.a * c_prev;  // diag - (-a) c'_{i-1}
    const double c = -s.a / m;
    t[size_t(i)] = glm::vec4(float(c), float(1.0 / m), float(sponge_factor(p, i, s.dt)), 0.0f);
    c_prev = c;
  }
  return t;
}

std::optional<RippleSource> waterline_dip(const glm::dvec3& centre, double radius, double level, double strength) {
  const double y = centre.y - level;
  if (!(std::abs(y) < radius)) return std::nullopt;
  const double a = std::sqrt(radius * radius - y * y);
  return RippleSource{{centre.x, centre.z}, 0.7 * a, strength * std::min(radius - y, a)};
}

double ripple_height_bound(double largest_radius, double strength) {
  return std::max(kMinHeightBound_m, kHeightBoundFactor * strength * largest_radius);
}

} // namespace snell::water
