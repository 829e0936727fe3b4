#include "water/spectrum.hpp"

#include <cmath>

namespace snell::water {

double pierson_moskowitz(double omega, double u19_5) {
  if (!(omega > 0.0) || !(u19_5 > 0.0)) return 0.0;
  const double w0 = kGravity / u19_5;
  const double r = w0 / omega;
  const double r2 = r * r;
  const double e = kPmBeta * r2 * r2;
  if (e > 700.0) return 0.0;
  const double w2 = omega * omega;
  return kPmAlpha * kGravity * kGravity / (w2 * w2 * omega) * std::exp(-e);
}

double pierson_moskowitz_peak(double u19_5) {
  if (!(u19_5 > 0.0)) return 0.0;
  return kGravity / u19_5 * std::pow(4.0 * kPmBeta / 5.0, 0.25);
}

} // namespace snell::water
