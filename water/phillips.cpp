#include "water/spectrum.hpp"

#include <cmath>

namespace snell::water {

double phillips_k(double k, double a, double u10, double small_wave_m) {
  if (!(k > 0.0) || !(u10 > 0.0) || !(a > 0.0)) return 0.0;
  const double L = u10 * u10 / kGravity;
  const double kl = k * L;
  const double e = 1.0 / (kl * kl) + k * k * small_wave_m * small_wave_m;
  if (e > 700.0) return 0.0;
  return kPi * a * std::exp(-e) / (k * k * k);
}

} // namespace snell::water
