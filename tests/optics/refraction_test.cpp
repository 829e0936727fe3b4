// Refraction (engine/optics/refraction.cpp) against published numbers and an
// independent form, each with its source:
// - the GLSL 4.60 specification's refract() (section 8.5, "Geometric
//   Functions"): k = 1 - eta^2 (1 - dot(N, I)^2); 0 if k < 0, else
//   eta I - (eta dot(N, I) + sqrt(k)) N, written out here on its own;
// - Snell's law n1 sin(theta_i) = n2 sin(theta_t) (Hecht, Optics, 4th ed., 4.4);
// - critical angles asin(1/n): 41.81 deg for glass n = 1.5, 48.61 deg for
//   water n = 1.333 (Snell's window), 24.41 deg for diamond n = 2.42
//   (Hecht, section 4.7);
// - Brewster's angle atan(n) = 56.31 deg for n = 1.5, where the unpolarised
//   reflectance is 0.0740 (Hecht, section 8.6; fresnel_test checks that value).
#include "engine/optics/fresnel.hpp"
#include "engine/optics/refraction.hpp"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace snell::optics::refraction_test {
namespace {

constexpr double kPi = std::numbers::pi;

// GLSL's refract(), from the specification's text.
glm::dvec3 glsl_refract(glm::dvec3 I, glm::dvec3 N, double eta) {
  const double d = N.x * I.x + N.y * I.y + N.z * I.z;
  const double k = 1.0 - eta * eta * (1.0 - d * d);
  if (k < 0.0) return glm::dvec3(0.0);
  return eta * I - (eta * d + std::sqrt(k)) * N;
}

TEST(Refraction, TheSeedsFormEqualsGlslRefract) {
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.1, 1.0, -0.2));
  for (double eta : {1.0 / 1.333, 1.0 / 1.5, 1.0 / 2.42, 1.0, 1.333, 1.5}) {
    for (int a = 0; a < 90; a += 7) {
      for (int b = 0; b < 360; b += 45) {
        // An incident direction at polar angle a about -n, azimuth b.
        const glm::dvec3 t = glm::normalize(glm::cross(n, glm::dvec3(1, 0, 0)));
        const glm::dvec3 u = glm::cross(n, t);
        const double th = a * kPi / 180, ph = b * kPi / 180;
        const glm::dvec3 I = -std::cos(th) * n + std::sin(th) * (std::cos(ph) * t + std::sin(ph) * u);
        const glm::dvec3 want = glsl_refract(I, n, eta);
        const auto got = refract(I, n, eta);
        if (want == glm::dvec3(0.0)) {
          EXPECT_FALSE(got) << "eta " << eta << " angle " << a;
          continue;
        }
        ASSERT_TRUE(got) << "eta " << eta << " angle " << a;
        EXPECT_NEAR(glm::length(*got - want), 0.0, 1e-14) << "eta " << eta << " angle " << a;
        EXPECT_NEAR(glm::length(*got), 1.0, 1e-14);
      }
    }
  }
}

TEST(Refraction, ObeysSnellsLaw) {
  const glm::dvec3 n(0, 1, 0);
  const double n1 = 1.0, n2 = 1.333;
  for (double deg : {0.0, 10.0, 30.0, 60.0, 89.0}) {
    const double th = deg * kPi / 180;
    const glm::dvec3 I(std::sin(th), -std::cos(th), 0.0);
    const auto T = refract(I, n, n1 / n2);
    ASSERT_TRUE(T);
    const double sin_t = std::sqrt(T->x * T->x + T->z * T->z);
    EXPECT_NEAR(n1 * std::sin(th), n2 * sin_t, 1e-14) << deg;
    EXPECT_LT(T->y, 0.0);  // onward, into the far medium
  }
}

TEST(Refraction, CriticalAnglesArePublishedValues) {
  EXPECT_NEAR(critical_angle_deg(1.5), 41.81, 0.005);
  EXPECT_NEAR(critical_angle_deg(1.333), 48.61, 0.005);
  EXPECT_NEAR(critical_angle_deg(2.42), 24.41, 0.005);
  // At the critical angle the refracted ray grazes; just past it there is none.
  for (double n : {1.333, 1.5, 2.42}) {
    const double c = critical_angle_deg(n) * kPi / 180;
    const glm::dvec3 N(0, -1, 0);  // inside, looking up at the surface
    const auto before = refract(glm::dvec3(std::sin(c - 1e-6), std::cos(c - 1e-6), 0), N, n);
    ASSERT_TRUE(before) << n;
    EXPECT_NEAR(before->y, 0.0, 1e-2) << n;
    EXPECT_FALSE(refract(glm::dvec3(std::sin(c + 1e-6), std::cos(c + 1e-6), 0), N, n)) << n;
    // ... and the exact Fresnel reflectance reaches 1 there.
    EXPECT_NEAR(fresnel_exact(std::cos(c + 1e-6), 1.0 / n), 1.0, 1e-12) << n;
  }
}

TEST(Refraction, BrewsterAngleIsPublished) {
  EXPECT_NEAR(brewster_angle_deg(1.0, 1.5), 56.31, 0.005);
  EXPECT_NEAR(fresnel_exact(std::cos(brewster_angle_deg(1.0, 1.5) * kPi / 180), 1.5), 0.0740, 5e-5);
  // At Brewster's angle the reflected and refracted rays are perpendicular.
  const double th = brewster_angle_deg(1.0, 1.5) * kPi / 180;
  const glm::dvec3 I(std::sin(th), -std::cos(th), 0);
  const glm::dvec3 R = I - 2.0 * glm::dot(I, glm::dvec3(0, 1, 0)) * glm::dvec3(0, 1, 0);
  const auto T = refract(I, glm::dvec3(0, 1, 0), 1.0 / 1.5);
  ASSERT_TRUE(T);
  EXPECT_NEAR(glm::dot(R, *T), 0.0, 1e-14);
}

TEST(Refraction, IndexOneIsUndeviatedAndGrazingIsFinite) {
  const glm::dvec3 n(0, 1, 0);
  const glm::dvec3 I = glm::normalize(glm::dvec3(0.3, -0.8, 0.1));
  const auto T = refract(I, n, 1.0);
  ASSERT_TRUE(T);
  EXPECT_NEAR(glm::length(*T - I), 0.0, 1e-15);
  // Grazing: the ray in the surface plane refracts to the critical angle.
  const auto g = refract(glm::dvec3(1, 0, 0), n, 1.0 / 1.5);
  ASSERT_TRUE(g);
  EXPECT_TRUE(std::isfinite(g->x) && std::isfinite(g->y));
  EXPECT_NEAR(std::asin(g->x) * 180 / kPi, critical_angle_deg(1.5), 1e-9);
}

} // namespace
} // namespace snell::optics::refraction_test
