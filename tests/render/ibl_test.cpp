// The CPU half of image-based lighting against closed forms and against a
// quadrature written here (sharing no code with engine/render/ibl.cpp):
// - the spherical-harmonic irradiance of a radiance in bands l <= 1 is exact:
//   for L(d) = c0 + c1 . d, E(n) = pi c0 + (2 pi / 3) c1 . n;
// - the split-sum table (A, B) against a midpoint quadrature of the GGX
//   specular lobe with Smith height-correlated masking over the hemisphere
//   (tests/render/ggx_reference.hpp).
#include "engine/render/env_cube.hpp"
#include "engine/render/ibl.hpp"
#include "tests/render/ggx_reference.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace snell::render {
namespace {
constexpr double kPi = std::numbers::pi;

TEST(Ibl, IrradianceOfALinearRadianceIsExact) {
  const glm::dvec3 c0(1.0, 0.5, 0.25), c1x(0.25, 0.0, 0.1), c1y(0.5, 0.2, 0.0), c1z(-0.1, 0.3, 0.2);
  auto radiance = [&](const glm::dvec3& d) { return c0 + c1x * d.x + c1y * d.y + c1z * d.z; };
  const CubeFaces cube = cube_from_radiance(64, radiance);
  const Sh9 e = sh9_irradiance(cube);
  double worst = 0;
  for (const glm::dvec3 n : {glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 0, -1), glm::dvec3(1, 1, 1),
                             glm::dvec3(-0.3, -0.8, 0.5)}) {
    const glm::dvec3 u = glm::normalize(n);
    const glm::dvec3 want = kPi * c0 + (2 * kPi / 3) * (c1x * u.x + c1y * u.y + c1z * u.z);
    const glm::dvec3 got = eval_sh9(e, u);
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(got[c] - want[c]) / want[c]);
  }
  std::printf("  worst relative error %.2e\n", worst);
  EXPECT_LT(worst, 1e-3);  // the cube's texel quadrature (64 x 64 per face)
}

TEST(Ibl, SplitSumMatchesAQuadratureOfTheLobe) {
  double worst = 0;
  for (double r : {0.3, 0.6, 1.0})
    for (double nv : {0.15, 0.5, 0.95}) {
      const glm::dvec2 want = test::ggx_lobe_albedo(nv, r), got = split_sum(nv, r);
      worst = std::max({worst, std::abs(got.x - want.x), std::abs(got.y - want.y)});
      EXPECT_NEAR(got.x, want.x, 5e-3) << "roughness " << r << " n.v " << nv;
      EXPECT_NEAR(got.y, want.y, 5e-3) << "roughness " << r << " n.v " << nv;
    }
  std::printf("  worst absolute difference %.2e\n", worst);
  // Smooth and head-on: all light comes back (A + B -> 1).
  const glm::dvec2 s = split_sum(1.0, 0.05);
  EXPECT_NEAR(s.x + s.y, 1.0, 1e-2);
}

TEST(Ibl, TableRowsAreRoughnessColumnsAreViewAngle) {
  const uint32_t n = 8;
  const auto t = brdf_table(n, 256);
  ASSERT_EQ(t.size(), size_t(n) * n * 2);
  const glm::dvec2 direct = split_sum((2 + 0.5) / n, (5 + 0.5) / n, 256);
  EXPECT_NEAR(t[(5 * n + 2) * 2], direct.x, 1e-6);
  EXPECT_NEAR(t[(5 * n + 2) * 2 + 1], direct.y, 1e-6);
}

} // namespace
} // namespace snell::render
