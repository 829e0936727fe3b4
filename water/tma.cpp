#include "water/spectrum.hpp"

#include <cmath>

namespace snell::water {

double kitaigorodskii_phi(double omega, double depth_m) {
  const double wh = omega * std::sqrt(depth_m / kGravity);
  if (wh <= 1.0) return 0.5 * wh * wh;
  if (wh < 2.0) return 1.0 - 0.5 * (2.0 - wh) * (2.0 - wh);
  return 1.0;
}

double tma(double omega, double alpha, double omega_p, double gamma, double depth_m) {
  return jonswap(omega, alpha, omega_p, gamma) * kitaigorodskii_phi(omega, depth_m);
}

} // namespace snell::water
