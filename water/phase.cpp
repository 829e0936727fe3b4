#include "water/phase.hpp"

#include "water/constants.hpp"

#include <cmath>

namespace snell::water {

namespace {
constexpr double kTwoPiHi = 6.283185307179586;       // nearest double to 2 pi
constexpr double kTwoPiLo = 2.4492935982947064e-16;  // 2 pi - kTwoPiHi
} // namespace

double reduce_phase(double omega, double t) {
  const double p = omega * t;
  if (!std::isfinite(p)) return 0.0;
  const double e = std::fma(omega, t, -p); // exact: omega t = p + e
  const double n = std::nearbyint(p / kTwoPiHi);
  double r = std::fma(-n, kTwoPiHi, p);
  r = std::fma(-n, kTwoPiLo, r);
  r += e;
  // r is now within a few ulps of [-pi, pi]; fold the edges.
  if (r >= kPi) r -= kTwoPi;
  if (r < -kPi) r += kTwoPi;
  return r;
}

float phase_f32(double omega, double t) {
  float f = static_cast<float>(reduce_phase(omega, t));
  if (f >= static_cast<float>(kPi)) f = -static_cast<float>(kPi);
  return f;
}

double quantise_omega(double omega, double period) {
  if (!(period > 0.0)) return omega;
  const double w0 = kTwoPi / period;
  return std::floor(omega / w0) * w0;
}

double wrap_time(double t, double period) {
  if (!(period > 0.0)) return t;
  double r = std::fmod(t, period); // exact in IEEE arithmetic
  if (r < 0.0) r += period;
  if (r >= period) r = 0.0;
  return r;
}

} // namespace snell::water
