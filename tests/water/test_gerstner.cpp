// Gerstner waves and sum of sines: steepness limit, Jacobian >= 0, analytic
// normals vs central finite differences of the displaced mesh.
#include "water/gerstner.hpp"
#include "water/sines.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace snell::water;

namespace {
std::vector<WaveComponent> waves(double q) {
  return {make_wave(0.8, 40.0, 0.0, q), make_wave(0.5, 23.0, 35.0, q),
          make_wave(0.3, 11.0, -70.0, q), make_wave(0.2, 7.5, 150.0, q),
          make_wave(0.1, 4.0, 95.0, q)};
}
double qwa_sum(const std::vector<WaveComponent>& w) {
  double s = 0.0;
  for (const auto& x : w) s += x.steepness * x.wavenumber * x.amplitude_m;
  return s;
}
} // namespace

TEST(Gerstner, SteepnessLimitWarns) {
  const SteepnessLimit ok = limit_steepness(waves(0.5));
  ASSERT_LT(ok.requested, 1.0);
  EXPECT_TRUE(ok.warning.empty());
  EXPECT_EQ(ok.scale, 1.0);
  const SteepnessLimit big = limit_steepness(waves(3.0));
  EXPECT_GT(big.requested, 1.0);
  EXPECT_FALSE(big.warning.empty());
  EXPECT_NE(big.warning.find("steepness"), std::string::npos);
  EXPECT_NEAR(qwa_sum(big.waves), 1.0, 1e-12);
  EXPECT_NEAR(big.scale * big.requested, 1.0, 1e-12);
}

// With sum Q w A = 1 (the limit), J >= 0 everywhere on a dense grid: the
// horizontal map is I - sum q_i sin(th_i) D_i D_i^T with |sum q_i sin| <= 1.
TEST(Gerstner, JacobianNonNegativeAtLimit) {
  const std::vector<WaveComponent> w = limit_steepness(waves(5.0)).waves;
  double jmin = 1e9;
  for (int i = 0; i < 300; ++i)
    for (int j = 0; j < 300; ++j) {
      const double x = i * 0.27, z = j * 0.27;
      jmin = std::min(jmin, gerstner_eval(w, x, z, 3.3).jacobian);
    }
  EXPECT_GE(jmin, -1e-12);
  EXPECT_LT(jmin, 0.6); // the test exercises steep parts of the surface
}

// Analytic tangents/normal vs central differences of P(x, z), step 1e-4 m:
// truncation ~ h^2 w^3 A ~ 1e-8, rounding ~ 1e-16 |P| / h ~ 1e-10.
TEST(Gerstner, NormalsMatchFiniteDifferences) {
  const std::vector<WaveComponent> w = limit_steepness(waves(0.9)).waves;
  const double h = 1e-4;
  for (double x = -5.0; x < 5.0; x += 0.73)
    for (double z = -5.0; z < 5.0; z += 0.61) {
      const GerstnerPoint p = gerstner_eval(w, x, z, 1.9);
      const glm::dvec3 tx = (gerstner_eval(w, x + h, z, 1.9).position - gerstner_eval(w, x - h, z, 1.9).position) / (2 * h);
      const glm::dvec3 tz = (gerstner_eval(w, x, z + h, 1.9).position - gerstner_eval(w, x, z - h, 1.9).position) / (2 * h);
      EXPECT_LT(glm::length(tx - p.tangent_x), 1e-6);
      EXPECT_LT(glm::length(tz - p.tangent_z), 1e-6);
      EXPECT_LT(glm::length(glm::normalize(glm::cross(tz, tx)) - p.normal), 1e-6);
      EXPECT_GT(p.normal.y, 0.0);
    }
  // Finch's eq. 12 is exact for a single wave.
  const std::vector<WaveComponent> one = {make_wave(0.5, 20.0, 30.0, 0.8 * 20.0 / (2 * M_PI) / 0.5)};
  for (double x = 0; x < 20; x += 1.3)
    EXPECT_LT(glm::length(gerstner_normal_finch(one, x, 2.0, 0.4) - gerstner_eval(one, x, 2.0, 0.4).normal), 1e-12);
}

// Sum of sines: analytic gradient/normal vs central differences of H.
TEST(Sines, NormalsMatchFiniteDifferences) {
  const std::vector<WaveComponent> w = waves(0.0);
  const double h = 1e-4;
  for (double x = -4.0; x < 4.0; x += 0.57)
    for (double z = -4.0; z < 4.0; z += 0.83) {
      const double hx = (sines_height(w, x + h, z, 2.0) - sines_height(w, x - h, z, 2.0)) / (2 * h);
      const double hz = (sines_height(w, x, z + h, 2.0) - sines_height(w, x, z - h, 2.0)) / (2 * h);
      const glm::dvec3 n = glm::normalize(glm::dvec3(-hx, 1.0, -hz));
      EXPECT_LT(glm::length(n - sines_normal(w, x, z, 2.0)), 1e-7);
    }
}

// make_wave: deep-water dispersion and travel direction. With phi = -omega
// a crest (th = pi/2) moves along +D at the phase speed sqrt(g/k).
TEST(Sines, WaveTravelsAlongDirectionAtPhaseSpeed) {
  const WaveComponent w = make_wave(1.0, 30.0, 60.0);
  const double k = 2 * M_PI / 30.0, c = std::sqrt(9.81 / k);
  EXPECT_NEAR(-w.phase_rate, std::sqrt(9.81 * k), 1e-12);
  const double t = 2.0, s = c * t;
  const double x0 = 1.0, z0 = 2.0;
  EXPECT_NEAR(sines_height({w}, x0, z0, 0.0),
              sines_height({w}, x0 + s * w.direction.x, z0 + s * w.direction.y, t), 1e-9);
}
