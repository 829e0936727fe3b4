// The cube-face cameras against the Vulkan specification's face table
// (cube_face.hpp's vulkan_cube_face, tested against the specification's
// numbers): a point seen along any direction must land in the face the table
// selects, at the (s, t) it gives, for every face and a grid of directions.
#include "engine/render/cube_camera.hpp"
#include "engine/render/cube_face.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace snell::render {
namespace {

TEST(CubeFaceCamera, EveryDirectionLandsWhereTheSpecTableSamplesIt) {
  const glm::dvec3 centre(3.0, -1.5, 7.25);
  int checked = 0;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j)
      for (int k = -4; k <= 4; ++k) {
        const glm::dvec3 d(i + 0.13, j - 0.07, k + 0.31);  // off the ties between axes
        const CubeCoord want = vulkan_cube_face(d);
        const CubeFaceCamera cam = cube_face_camera(centre, want.face, 0.05, 500.0);
        const glm::dvec4 clip = cam.camera.view_proj * glm::dvec4(centre + 10.0 * glm::normalize(d), 1.0);
        ASSERT_GT(clip.w, 0.0);
        const double s = 0.5 * clip.x / clip.w + 0.5, t = 0.5 * clip.y / clip.w + 0.5;  // NDC y down = t down
        EXPECT_NEAR(s, want.s, 1e-12) << "face " << want.face << " d " << d.x << " " << d.y << " " << d.z;
        EXPECT_NEAR(t, want.t, 1e-12) << "face " << want.face;
        const double z = clip.z / clip.w;  // reversed Z: in (0, 1) between far and near
        EXPECT_GT(z, 0.0);
        EXPECT_LT(z, 1.0);
        ++checked;
      }
  EXPECT_EQ(checked, 729);
}

TEST(CubeFaceCamera, EveryFaceIsMirroredAndLooksAlongItsAxis) {
  const glm::dvec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (uint32_t f = 0; f < 6; ++f) {
    const CubeFaceCamera cam = cube_face_camera(glm::dvec3(0.0), f, 0.1, 100.0);
    EXPECT_TRUE(cam.mirrored) << f;  // the table's s, t and its axis form a left-handed basis
    EXPECT_NEAR(glm::length(cam.camera.forward - axes[f]), 0.0, 1e-15) << f;
  }
  EXPECT_STREQ(cube_face_name(3), "ny");
}

} // namespace
} // namespace snell::render
