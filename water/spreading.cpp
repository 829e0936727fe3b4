#include "water/spreading.hpp"

#include "water/constants.hpp"

#include <cmath>

namespace snell::water {

double wrap_angle(double theta) {
  double t = std::remainder(theta, kTwoPi); // [-pi, pi]
  if (t <= -kPi) t += kTwoPi;
  return t;
}

double hasselmann_s(double omega, double omega_p, double u10) {
  if (!(omega_p > 0.0) || !(omega > 0.0)) return 0.0;
  const double r = omega / omega_p;
  if (r < 1.0) return 6.97 * std::pow(r, 4.06);
  const double cp = kGravity / omega_p;
  const double mu = -2.33 - 1.45 * (u10 / cp - 1.17);
  return 9.77 * std::pow(r, mu);
}

double cos2s_normaliser(double s) {
  if (!(s > 0.0)) return 1.0 / kTwoPi;
  return std::exp(std::lgamma(s + 1.0) - std::lgamma(s + 0.5)) / (2.0 * std::sqrt(kPi));
}

double cos2s(double theta, double s) {
  const double c = std::abs(std::cos(0.5 * wrap_angle(theta)));
  if (!(s > 0.0)) return 1.0 / kTwoPi;
  return cos2s_normaliser(s) * std::pow(c, 2.0 * s);
}

double donelan_banner_beta(double r) {
  if (!(r > 0.0)) return 0.0;
  if (r < 0.95) return 2.61 * std::pow(r, 1.3);
  if (r < 1.6) return 2.28 * std::pow(r, -1.3);
  const double e = -0.4 + 0.8393 * std::exp(-0.567 * std::log(r * r));
  return std::pow(10.0, e);
}

double donelan_banner(double theta, double beta) {
  if (!(beta > 1e-9)) return 1.0 / kTwoPi; // beta -> 0: sech^2 -> 1, norm -> 1/(2 pi)
  const double bt = beta * wrap_angle(theta);
  if (std::abs(bt) > 350.0) return 0.0;
  const double ch = std::cosh(bt);
  return beta / (2.0 * std::tanh(beta * kPi)) / (ch * ch);
}

double spreading(const SpreadingParams& p, double omega, double theta) {
  double d = 1.0 / kTwoPi;
  if (p.omega_p > 0.0) {
    switch (p.kind) {
    case SpreadingKind::Cos2s: d = cos2s(theta, hasselmann_s(omega, p.omega_p, p.wind_speed)); break;
    case SpreadingKind::DonelanBanner:
      d = donelan_banner(theta, donelan_banner_beta(omega / p.omega_p));
      break;
    case SpreadingKind::Cos2: {
      const double c = std::cos(theta);
      d = c * c / kPi;
      break;
    }
    }
  }
  if (p.swell > 0.0) d = (1.0 - p.swell) * d + p.swell * cos2s(theta, kSwellS);
  return d;
}

} // namespace snell::water
