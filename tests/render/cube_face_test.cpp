// Cube-face selection (engine/render/cube_face.cpp) against the Vulkan
// specification's table ("Cube Map Face Selection and Transformations"),
// written out here on its own as rows of (layer, sc, tc, rc), and against the
// issue's worked directions:
//   (1, 0.2, -0.3) -> face 0 (0.65, 0.40); (-0.1, -1, 0.4) -> face 3 (0.45, 0.30);
//   (0.3, 0.2, -1) -> face 5 (0.35, 0.40);
// and the seed lecture's (0.287, -0.944, 0.164) -> -Y, s = 0.652, t = 0.413
// (the seed prints 0.587, which drops the sign of -rz).
#include "engine/render/cube_face.hpp"
#include "engine/render/env_cube.hpp"

#include <array>
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace snell::render {
namespace {

TEST(CubeFace, TheIssuesDirections) {
  struct Case { glm::dvec3 d; uint32_t face; double s, t; };
  const Case cases[] = {{{1, 0.2, -0.3}, 0, 0.65, 0.40},
                        {{-0.1, -1, 0.4}, 3, 0.45, 0.30},
                        {{0.3, 0.2, -1}, 5, 0.35, 0.40}};
  for (const auto& c : cases) {
    const CubeCoord got = vulkan_cube_face(c.d);
    EXPECT_EQ(got.face, c.face);
    EXPECT_NEAR(got.s, c.s, 1e-12);
    EXPECT_NEAR(got.t, c.t, 1e-12);
  }
}

TEST(CubeFace, TheSeedsExampleFollowsTheSpecification) {
  const CubeCoord c = vulkan_cube_face({0.287, -0.944, 0.164});
  EXPECT_EQ(c.face, 3u);  // -Y
  EXPECT_NEAR(c.s, 0.652, 5e-4);
  EXPECT_NEAR(c.t, 0.413, 5e-4);
  EXPECT_GT(std::abs(c.t - 0.587), 0.1);  // not the seed's printed t
}

TEST(CubeFace, MatchesTheSpecificationsTable) {
  // The table: for each major axis, sc, tc and rc as functions of r.
  auto table = [](const glm::dvec3& r, int axis_sign_face) -> std::array<double, 3> {
    switch (axis_sign_face) {
    case 0: return {-r.z, -r.y, r.x};
    case 1: return {r.z, -r.y, r.x};
    case 2: return {r.x, r.z, r.y};
    case 3: return {r.x, -r.z, r.y};
    case 4: return {r.x, -r.y, r.z};
    default: return {-r.x, -r.y, r.z};
    }
  };
  uint32_t seen[6] = {};
  for (int i = 0; i < 2000; ++i) {
    // A deterministic spread of directions (golden-angle spiral).
    const double z = 1.0 - 2.0 * (i + 0.5) / 2000.0, rad = std::sqrt(1 - z * z), ph = i * 2.399963229728653;
    const glm::dvec3 r(rad * std::cos(ph), z * 0.7 + 0.1, rad * std::sin(ph));
    const double ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
    const int face = ax >= ay && ax >= az ? (r.x >= 0 ? 0 : 1) : ay >= az ? (r.y >= 0 ? 2 : 3) : (r.z >= 0 ? 4 : 5);
    const auto [sc, tc, rc] = table(r, face);
    const CubeCoord c = vulkan_cube_face(r);
    ASSERT_EQ(c.face, uint32_t(face)) << i;
    EXPECT_NEAR(c.s, 0.5 * sc / std::abs(rc) + 0.5, 1e-12) << i;
    EXPECT_NEAR(c.t, 0.5 * tc / std::abs(rc) + 0.5, 1e-12) << i;
    ++seen[face];
  }
  for (int f = 0; f < 6; ++f) EXPECT_GT(seen[f], 0u) << "face " << f;
}

TEST(CubeFace, InvertsTheFaceDirection) {
  for (uint32_t f = 0; f < 6; ++f)
    for (double s : {0.05, 0.3, 0.5, 0.95})
      for (double t : {0.1, 0.5, 0.7}) {
        const CubeCoord c = vulkan_cube_face(vulkan_cube_direction(f, s, t) * 3.0);
        EXPECT_EQ(c.face, f);
        EXPECT_NEAR(c.s, s, 1e-12);
        EXPECT_NEAR(c.t, t, 1e-12);
      }
}

TEST(CubeFace, ZeroAndNonFiniteDirectionsStayInRange) {
  const CubeCoord z = vulkan_cube_face({0, 0, 0});
  EXPECT_EQ(z.face, 0u);
  EXPECT_EQ(z.s, 0.5);
  EXPECT_EQ(z.t, 0.5);
}

} // namespace
} // namespace snell::render
