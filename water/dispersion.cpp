#include "water/dispersion.hpp"

#include "water/constants.hpp"

#include <cmath>

namespace snell::water {

namespace {
constexpr double kDeepKh = 20.0; // tanh(20) = 1 - 8e-18
}

double dispersion_omega(double k, double depth_m) {
  if (!(k > 0.0)) return 0.0;
  const double kh = k * depth_m;
  const double t = kh > kDeepKh ? 1.0 : std::tanh(kh);
  return std::sqrt(kGravity * k * t);
}

double dispersion_k(double omega, double depth_m) {
  if (!(omega > 0.0)) return 0.0;
  const double k_deep = omega * omega / kGravity;
  const double y = k_deep * depth_m; // = x tanh x, x = k h
  if (y > kDeepKh) return k_deep;    // x > y > 20: tanh x == 1
  // Fenton & McKee (1990) explicit start, error < 1.5 %.
  double x = y / std::pow(std::tanh(std::pow(y, 0.75)), 2.0 / 3.0);
  if (!(x > 0.0) || !std::isfinite(x)) x = std::sqrt(y);
  for (int it = 0; it < 60; ++it) {
    const double t = std::tanh(x);
    const double f = x * t - y;
    const double sech2 = 1.0 - t * t;
    const double df = t + x * sech2;
    const double dx = f / df;
    x -= dx;
    if (std::abs(dx) <= 1e-16 * x) break;
  }
  return x / depth_m;
}

double phase_speed(double k, double depth_m) {
  if (!(k > 0.0)) return std::sqrt(kGravity * depth_m);
  return dispersion_omega(k, depth_m) / k;
}

double group_speed(double k, double depth_m) {
  const double c = phase_speed(k, depth_m);
  const double two_kh = 2.0 * k * depth_m;
  if (two_kh > 2.0 * kDeepKh) return 0.5 * c;
  if (two_kh < 1e-8) return c; // 2kh/sinh(2kh) = 1 - (2kh)^2/6
  return 0.5 * c * (1.0 + two_kh / std::sinh(two_kh));
}

} // namespace snell::water
