#include "water/surface_march.hpp"

#include <algorithm>

namespace snell::water {

std::optional<double> march_to_surface(const std::function<double(double x, double z)>& height, const glm::dvec3& o,
                                       const glm::dvec3& d, double t_max, const SurfaceMarch& m) {
  auto f = [&](double s) {
    const glm::dvec3 p = o + s * d;
    return p.y - height(p.x, p.z);
  };
  double a = 0;
  if (f(0) <= 0) return std::nullopt;  // the eye under the surface
  while (a < t_max) {
    const double b = a + std::max(m.min_step_m, m.step_fraction * a);
    if (f(b) <= 0) {
      double lo = a, hi = b;
      for (int i = 0; i < m.max_bisections && hi - lo > m.tolerance_m; ++i) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) > 0 ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
    a = b;
  }
  return std::nullopt;
}

} // namespace snell::water
