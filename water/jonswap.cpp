#include "water/spectrum.hpp"

#include <algorithm>
#include <cmath>

namespace snell::water {

double jonswap(double omega, double alpha, double omega_p, double gamma) {
  if (!(omega > 0.0) || !(omega_p > 0.0) || !(alpha > 0.0)) return 0.0;
  const double r = omega_p / omega;
  const double r2 = r * r;
  const double e = 1.25 * r2 * r2;
  if (e > 700.0) return 0.0;
  const double sigma = omega <= omega_p ? 0.07 : 0.09;
  const double d = (omega - omega_p) / (sigma * omega_p);
  const double peak = std::pow(gamma, std::exp(-0.5 * d * d));
  const double w2 = omega * omega;
  return alpha * kGravity * kGravity / (w2 * w2 * omega) * std::exp(-e) * peak;
}

double jonswap_full_development_chi() {
  // 22 chi^(-1/3) = w_pm U10 / g = 0.877.. / 1.026
  const double wp_u10_over_g = std::pow(4.0 * kPmBeta / 5.0, 0.25) / kU195PerU10;
  const double c = 22.0 / wp_u10_over_g;
  return c * c * c;
}

JonswapFetch jonswap_from_fetch(double u10, double fetch_m) {
  JonswapFetch out;
  if (!(u10 > 0.0) || !(fetch_m > 0.0)) return out;
  const double chi_fd = jonswap_full_development_chi();
  double chi = kGravity * fetch_m / (u10 * u10);
  if (chi >= chi_fd) {
    chi = chi_fd;
    out.fully_developed = true;
  }
  out.chi = chi;
  out.omega_p = 22.0 * kGravity / u10 * std::pow(chi, -1.0 / 3.0);
  if (out.fully_developed) // exactly the PM peak (no round-off drift)
    out.omega_p = pierson_moskowitz_peak(u19_5_from_u10(u10));
  out.alpha = 0.076 * std::pow(chi, -0.22);
  return out;
}

} // namespace snell::water
