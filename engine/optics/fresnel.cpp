#include "engine/optics/fresnel.hpp"

#include <algorithm>
#include <cmath>

namespace snell::optics {

double fresnel_exact(double cos_i, std::complex<double> eta) {
  cos_i = std::clamp(cos_i, 0.0, 1.0);
  const double sin2_i = 1.0 - cos_i * cos_i;
  // Snell's law with complex indices; the principal root. Past the critical
  // angle of a dielectric cos_t is imaginary and |r_s| = |r_p| = 1.
  const std::complex<double> cos_t = std::sqrt(1.0 - sin2_i / (eta * eta));
  const std::complex<double> rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  const std::complex<double> rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  return 0.5 * (std::norm(rs) + std::norm(rp));
}

double fresnel_exact(double cos_i, double eta) { return fresnel_exact(cos_i, std::complex<double>(eta, 0.0)); }

double reflectance_f0(std::complex<double> eta) {
  const double n = eta.real(), k = eta.imag();
  return ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
}

double fresnel_schlick(double cos_i, double f0) {
  const double m = 1.0 - std::clamp(cos_i, 0.0, 1.0);
  return f0 + (1.0 - f0) * m * m * m * m * m;
}

double fresnel_cg(double cos_i, const CgFresnel& p) {
  const double m = 1.0 - std::clamp(cos_i, 0.0, 1.0);
  return std::clamp(p.bias + p.scale * std::pow(m, p.power), 0.0, 1.0);
}

} // namespace snell::optics
