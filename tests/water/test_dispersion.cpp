// Linear dispersion w^2 = g k tanh(kh), g = 9.81: limits, inverse, group speed.
#include "water/dispersion.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace snell::water::dispersion_test {

namespace {
constexpr double g = 9.81;
}

// Deep water (kh >> 1): c = sqrt(g/k), cg = c/2 (Airy theory, e.g. Stewart 16.2).
TEST(Dispersion, DeepLimit) {
  for (double k : {0.01, 0.1, 1.0, 10.0, 1e4}) {
    const double h = 1e4;
    if (k * h < 30.0) continue;
    EXPECT_NEAR(phase_speed(k, h) / std::sqrt(g / k), 1.0, 1e-12) << k;
    EXPECT_NEAR(group_speed(k, h) / (0.5 * std::sqrt(g / k)), 1.0, 1e-12) << k;
  }
}

// Shallow water (kh << 1): c -> sqrt(g h), cg -> c; leading correction
// c = sqrt(gh) (1 - (kh)^2/6), so kh = 1e-4 agrees to ~2e-9.
TEST(Dispersion, ShallowLimit) {
  for (double h : {0.05, 1.0, 10.0}) {
    const double k = 1e-4 / h;
    EXPECT_NEAR(phase_speed(k, h) / std::sqrt(g * h), 1.0, 1e-8) << h;
    EXPECT_NEAR(group_speed(k, h) / phase_speed(k, h), 1.0, 1e-8) << h;
  }
}

// k(omega(k)) = k to 1e-10 relative over k 1e-4..1e4 rad/m and h 0.05 m..10 km.
TEST(Dispersion, InverseRoundTrip) {
  for (double h = 0.05; h <= 1e4 * 1.0001; h *= 1.5)
    for (double k = 1e-4; k <= 1e4 * 1.0001; k *= 1.3) {
      const double w = dispersion_omega(k, h);
      ASSERT_TRUE(std::isfinite(w) && w > 0.0);
      const double k2 = dispersion_k(w, h);
      ASSERT_TRUE(std::isfinite(k2));
      EXPECT_NEAR(k2 / k, 1.0, 1e-10) << "k=" << k << " h=" << h;
    }
  EXPECT_EQ(dispersion_k(0.0, 10.0), 0.0);
  EXPECT_EQ(dispersion_omega(0.0, 10.0), 0.0);
}

// cg = d omega / dk against a central difference (relative step 1e-5).
TEST(Dispersion, GroupSpeedIsDerivative) {
  for (double h : {0.05, 0.5, 3.0, 30.0, 1e4})
    for (double k = 1e-3; k < 1e3; k *= 2.1) {
      const double dk = 1e-5 * k;
      const double fd = (dispersion_omega(k + dk, h) - dispersion_omega(k - dk, h)) / (2.0 * dk);
      EXPECT_NEAR(group_speed(k, h) / fd, 1.0, 1e-7) << "k=" << k << " h=" << h;
    }
}

TEST(Dispersion, Monotonic) {
  double prev = 0.0;
  for (double k = 1e-4; k < 1e4; k *= 1.1) {
    const double w = dispersion_omega(k, 2.0);
    EXPECT_GT(w, prev);
    prev = w;
  }
}

} // namespace snell::water::dispersion_test
