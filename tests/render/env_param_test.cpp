// The environment parameterizations' CPU direction <-> texel pairs
// (engine/render/env_param.cpp): round trips both ways, the points each
// convention fixes, the memory budget, and what a built map gives back.
#include "engine/render/env_param.hpp"

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace snell::render {
namespace {

constexpr EnvParam kMaps[] = {EnvParam::Sphere, EnvParam::DualParaboloid, EnvParam::LatLong};

std::vector<glm::dvec3> random_dirs(int n) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  std::vector<glm::dvec3> out;
  while (int(out.size()) < n) {
    glm::dvec3 d(g(rng), g(rng), g(rng));
    if (glm::length(d) > 1e-3) out.push_back(glm::normalize(d));
  }
  return out;
}

TEST(EnvParam, DirectionToTexelAndBack) {
  for (EnvParam p : kMaps) {
    double worst = 0;
    for (const auto& d : random_dirs(20000)) {
      if (p == EnvParam::Sphere && d.z < -0.999) continue;    // the sphere map's rim point
      if (p == EnvParam::LatLong && std::abs(d.y) > 0.9999) continue;  // the poles' longitude
      worst = std::max(worst, glm::length(env_dir(p, env_uv(p, d)) - d));
    }
    EXPECT_LT(worst, 1e-9) << to_string(p);
  }
}

TEST(EnvParam, TexelToDirectionAndBack) {
  for (EnvParam p : kMaps)
    for (uint32_t layer = 0; layer < (p == EnvParam::DualParaboloid ? 2u : 1u); ++layer)
      for (int j = 1; j < 40; ++j)
        for (int i = 1; i < 40; ++i) {
          const glm::dvec2 uv(i / 40.0, j / 40.0);
          if (p != EnvParam::LatLong && glm::length(uv - 0.5) > 0.499) continue;  // outside the disk
          const EnvUv back = env_uv(p, env_dir(p, {layer, uv}));
          if (p == EnvParam::DualParaboloid && glm::length(uv - 0.5) > 0.4999) continue;
          EXPECT_EQ(back.layer, layer) << to_string(p);
          EXPECT_NEAR(back.uv.x, uv.x, 1e-9) << to_string(p) << " " << i << "," << j;
          EXPECT_NEAR(back.uv.y, uv.y, 1e-9) << to_string(p) << " " << i << "," << j;
        }
}

TEST(EnvParam, ParaboloidLayersSitSideBySide) {
  const EnvParam p = EnvParam::DualParaboloid;
  EXPECT_NEAR(env_image_uv(p, env_uv(p, {0, 0, 1})).x, 0.25, 1e-15);
  EXPECT_NEAR(env_image_uv(p, env_uv(p, {0, 0, -1})).x, 0.75, 1e-15);
  // The seam: both layers' inner edges are +X.
  EXPECT_NEAR(glm::length(env_dir(p, env_uv_of_image(p, {0.4999999, 0.5})) - glm::dvec3(1, 0, 0)), 0, 1e-5);
  EXPECT_NEAR(glm::length(env_dir(p, env_uv_of_image(p, {0.5000001, 0.5})) - glm::dvec3(1, 0, 0)), 0, 1e-5);
  for (double u : {0.1, 0.3, 0.6, 0.9}) {
    const glm::dvec2 back = env_image_uv(p, env_uv_of_image(p, {u, 0.4}));
    EXPECT_NEAR(back.x, u, 1e-15);
  }
}

TEST(EnvParam, FixedPointsOfEachConvention) {
  const double r = 0.5 + 1 / (2 * std::sqrt(2.0));  // +X in the sphere map: m = 2 sqrt(2)
  auto uv = [](EnvParam p, glm::dvec3 d) { return env_uv(p, d); };
  EXPECT_NEAR(uv(EnvParam::Sphere, {0, 0, 1}).uv.x, 0.5, 1e-15);
  EXPECT_NEAR(uv(EnvParam::Sphere, {1, 0, 0}).uv.x, r, 1e-15);
  EXPECT_NEAR(uv(EnvParam::Sphere, {0, 1, 0}).uv.y, r, 1e-15);
  EXPECT_NEAR(glm::length(uv(EnvParam::Sphere, {0, 0, -1}).uv - 0.5), 0.5, 1e-12);  // the rim
  EXPECT_EQ(uv(EnvParam::DualParaboloid, {0, 0, 1}).layer, 0u);
  EXPECT_EQ(uv(EnvParam::DualParaboloid, {0, 0, -1}).layer, 1u);
  EXPECT_NEAR(uv(EnvParam::DualParaboloid, {0, 0, -1}).uv.x, 0.5, 1e-15);
  EXPECT_NEAR(uv(EnvParam::DualParaboloid, {1, 0, 0}).uv.x, 1.0, 1e-15);  // the front layer's rim
  EXPECT_NEAR(uv(EnvParam::LatLong, {0, 0, 1}).uv.x, 0.5, 1e-15);
  EXPECT_NEAR(uv(EnvParam::LatLong, {1, 0, 0}).uv.x, 0.75, 1e-15);
  EXPECT_NEAR(uv(EnvParam::LatLong, {0, 1, 0}).uv.y, 0.0, 1e-15);
  EXPECT_NEAR(uv(EnvParam::LatLong, {0, -1, 0}).uv.y, 1.0, 1e-15);
}

TEST(EnvParam, MapsFillTheirBudget) {
  for (EnvParam p : kMaps)
    for (uint64_t budget : {uint64_t(1) << 20, uint64_t(6) * 256 * 256 * 16}) {
      const glm::uvec2 e = env_param_extent(p, budget);
      const uint64_t bytes = uint64_t(e.x) * e.y * 16;
      EXPECT_LE(bytes, budget) << to_string(p);
      EXPECT_GT(bytes, 0.98 * double(budget)) << to_string(p);
      EXPECT_EQ(e.x, p == EnvParam::Sphere ? e.y : 2 * e.y) << to_string(p);
    }
  EXPECT_EQ(env_param_extent(EnvParam::Sphere, 16).y, 8u);  // a floor of 8 texels
  // The cube: its face, six of which fill the budget.
  for (uint64_t budget : {uint64_t(1) << 20, uint64_t(6) * 256 * 256 * 16, uint64_t(3) << 20}) {
    const glm::uvec2 e = env_param_extent(EnvParam::Cube, budget);
    const uint64_t bytes = 6 * uint64_t(e.x) * e.y * 16;
    EXPECT_EQ(e.x, e.y);
    EXPECT_LE(bytes, budget);
    EXPECT_GT(bytes, 0.98 * double(budget));
  }
  EXPECT_EQ(env_param_extent(EnvParam::Cube, uint64_t(6) * 256 * 256 * 16).x, 256u);
}

// A built map gives the function it was built from back, to its resampling
// error: (1 + d) / 2 per channel, 1 MiB maps, every direction but the sphere
// map's rim (the 20 degrees round -Z squeezed into its outer texels).
TEST(EnvParam, BuiltMapsReturnTheirEnvironment) {
  auto f = [](const glm::dvec3& d) { return 0.5 * (1.0 + d); };
  for (EnvParam p : kMaps) {
    const EnvParamMap m = build_env_param_map(p, 1 << 20, f);
    double worst = 0;
    for (const auto& d : random_dirs(5000)) {
      if (p == EnvParam::Sphere && d.z < -std::cos(20 * 3.14159265358979 / 180)) continue;
      worst = std::max(worst, glm::length(sample_env_param_bilinear(m, d) - f(d)));
    }
    std::printf("  %-16s %ux%u: worst |sample - f| = %.2e\n", to_string(p).c_str(), m.width, m.height, worst);
    EXPECT_LT(worst, 5e-3) << to_string(p);
  }
}

} // namespace
} // namespace snell::render
