// Fresnel reflectance (engine/optics/fresnel.cpp) against published values and
// closed forms, each with its source:
// - normal incidence ((n - 1)/(n + 1))^2: 0.04 for n = 1.5 (Hecht, Optics,
//   4th ed., eq. 4.67), 0.020373 for water, n = 1.333;
// - Brewster's angle atan(n), where r_p = 0 and the unpolarised reflectance is
//   ((n^2 - 1)/(n^2 + 1))^2 / 2 = 0.0739645 for n = 1.5 (Hecht, section 8.6);
// - total internal reflection past asin(1/n) = 41.810 deg from inside n = 1.5;
// - Schlick's largest error against the exact form for n = 1.5: 0.03569 at
//   84.97 deg (a dense sweep in double; the figure is 0.0357 near 85 deg).
#include "engine/optics/fresnel.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace snell::optics {
namespace {

constexpr double kPi = std::numbers::pi;
double rad(double deg) { return deg * kPi / 180.0; }

TEST(Fresnel, NormalIncidenceMatchesTheClosedForm) {
  EXPECT_NEAR(fresnel_exact(1.0, 1.5), 0.04, 1e-15);
  EXPECT_NEAR(fresnel_schlick(1.0, 0.04), 0.04, 1e-15);
  EXPECT_NEAR(reflectance_f0(1.5), 0.04, 1e-15);
  EXPECT_NEAR(fresnel_exact(1.0, 1.333), 0.020373, 5e-7);
  // From the denser side the normal reflectance is the same.
  EXPECT_NEAR(fresnel_exact(1.0, 1.0 / 1.5), 0.04, 1e-15);
}

TEST(Fresnel, BrewsterAngleReflectsOnlyTheSPolarisation) {
  const double n = 1.5, theta_b = std::atan(n);
  EXPECT_NEAR(theta_b * 180 / kPi, 56.3099, 1e-4);
  const double expected = 0.5 * std::pow((n * n - 1) / (n * n + 1), 2);
  EXPECT_NEAR(expected, 0.0739645, 1e-7);
  EXPECT_NEAR(fresnel_exact(std::cos(theta_b), n), expected, 1e-12);
  // It is the minimum of the p part, not of the total: the total rises monotonically.
  EXPECT_LT(fresnel_exact(std::cos(theta_b - rad(1)), n), fresnel_exact(std::cos(theta_b), n));
}

TEST(Fresnel, TotalInternalReflectionPastTheCriticalAngle) {
  const double eta = 1.0 / 1.5;  // from glass into air
  const double critical = std::asin(eta) * 180 / kPi;
  EXPECT_NEAR(critical, 41.8103, 1e-4);
  EXPECT_LT(fresnel_exact(std::cos(rad(critical - 0.2)), eta), 1.0);
  EXPECT_GT(fresnel_exact(std::cos(rad(critical - 0.2)), eta), 0.2);  // steep rise just inside
  for (double a : {critical + 0.01, 45.0, 60.0, 89.9, 90.0})
    EXPECT_NEAR(fresnel_exact(std::cos(rad(a)), eta), 1.0, 1e-12) << a;
}

TEST(Fresnel, GrazingIncidenceReflectsEverything) {
  EXPECT_NEAR(fresnel_exact(0.0, 1.5), 1.0, 1e-12);
  EXPECT_NEAR(fresnel_exact(0.0, std::complex<double>(0.2, 3.0)), 1.0, 1e-12);
  EXPECT_NEAR(fresnel_schlick(0.0, 0.04), 1.0, 1e-15);
}

TEST(Fresnel, SchlickLargestErrorForGlass) {
  const double n = 1.5, f0 = reflectance_f0(n);
  double worst = 0, at = 0;
  const int steps = 180000;
  for (int i = 0; i <= steps; ++i) {
    const double theta = 0.5 * kPi * i / steps;
    const double e = std::abs(fresnel_schlick(std::cos(theta), f0) - fresnel_exact(std::cos(theta), n));
    if (e > worst) worst = e, at = theta * 180 / kPi;
  }
  EXPECT_NEAR(worst, 0.03569, 5e-5);
  EXPECT_NEAR(at, 84.97, 0.05);
}

TEST(Fresnel, ConductorReducesToTheDielectricWithoutAbsorption) {
  for (double deg : {0.0, 20.0, 45.0, 70.0, 85.0}) {
    const double c = std::cos(rad(deg));
    // The real-eta form is the complex one; check against the textbook
    // real-valued equations written out here instead.
    const double n = 1.7, sin_t = std::sin(rad(deg)) / n, cos_t = std::sqrt(1 - sin_t * sin_t);
    const double rs = (c - n * cos_t) / (c + n * cos_t), rp = (n * c - cos_t) / (n * c + cos_t);
    EXPECT_NEAR(fresnel_exact(c, std::complex<double>(n, 0.0)), 0.5 * (rs * rs + rp * rp), 1e-14) << deg;
  }
  // Normal incidence of an absorbing medium: the closed form.
  for (auto eta : {std::complex<double>(0.14, 3.7), std::complex<double>(1.02, 6.6), std::complex<double>(2.9, 3.1)})
    EXPECT_NEAR(fresnel_exact(1.0, eta), reflectance_f0(eta), 1e-14);
}

TEST(Fresnel, StaysInTheUnitInterval) {
  for (auto eta : {std::complex<double>(1.0 / 1.333, 0), std::complex<double>(1.333, 0),
                   std::complex<double>(0.05, 4.5), std::complex<double>(2.9, 3.1)})
    for (int i = 0; i <= 1000; ++i) {
      const double f = fresnel_exact(i / 1000.0, eta);
      EXPECT_TRUE(f >= 0 && f <= 1 + 1e-12) << eta << " " << i;
    }
}

TEST(Fresnel, CgFormIsTheClampedPower) {
  const CgFresnel p{0.0, 1.0, 5.0};
  for (double c : {0.0, 0.3, 0.7, 1.0}) EXPECT_NEAR(fresnel_cg(c, p), std::pow(1 - c, 5), 1e-15);
  EXPECT_EQ(fresnel_cg(0.0, {0.5, 1.0, 2.0}), 1.0);   // clamped above
  EXPECT_EQ(fresnel_cg(1.0, {-0.2, 1.0, 2.0}), 0.0);  // clamped below
  EXPECT_NEAR(fresnel_cg(0.5, {0.1, 0.8, 3.0}), 0.1 + 0.8 * 0.125, 1e-15);
}

} // namespace
} // namespace snell::optics
