// The float data for the vertex shader (to_gpu) evaluated with a C++ copy of
// the GLSL projected_grid_point() in float matches the double-precision grid.
#include "tests/grid/grid_test_util.hpp"
#include "water/projected_grid.hpp"

#include <gtest/gtest.h>

namespace snell::test_grid {
namespace {

// Line-for-line copy of projected_grid_point() in shaders/shared/projected_grid.h.
glm::vec3 shader_point(const gpu::ProjectedGrid& g, glm::vec2 uv, bool& clamped) {
  const glm::vec4 A = g.grid_to_world_ray * glm::vec4(uv, 0.0f, 1.0f);
  const glm::vec4 B = g.grid_to_world_ray * glm::vec4(uv, 1.0f, 1.0f);
  const glm::vec3 a = glm::vec3(A) / A.w;
  const glm::vec3 b = glm::vec3(B) / B.w;
  const float h = g.plane.x;
  const float len = glm::length(b - a);
  const float descent = a.y - b.y;
  clamped = !(descent > g.plane.z * len);
  const float t = clamped ? g.plane.w : std::min((a.y - h) / descent, g.plane.w);
  glm::vec3 p = a + t * (b - a);
  p.y = h;
  return p;
}

struct GpuCase {
  glm::dvec3 eye;
  double pitch;
  double far_m;
};

TEST(ProjectedGridGpu, FloatShaderMathMatchesDouble) {
  const water::WaterVolume vol{3.0, 0.5, 0.5, 0.5};
  // Camera far from the world origin: positions relative to the camera keep float error small.
  for (const GpuCase& c : {GpuCase{{20000.0, 5.0, -35000.0}, -5.0, 3000.0}, GpuCase{{0.0, 1000.0, 0.0}, -40.0, 20000.0},
                           GpuCase{{-7.0, 0.5, 3.0}, 0.0, 2000.0}, GpuCase{{0.0, -2.0, 0.0}, 20.0, 2000.0}}) {
    const TestCamera cam = make_camera(c.eye, c.pitch, 33, 60, 16.0 / 9.0, 0.1, c.far_m);
    const water::ProjectedGrid g = water::build_projected_grid(cam.view_proj, cam.eye, vol);
    ASSERT_TRUE(g.visible);
    const gpu::ProjectedGrid gg = water::to_gpu(g, vol, cam.eye, {128, 256});
    EXPECT_EQ(gg.dims.x, 128);
    EXPECT_EQ(gg.dims.y, 256);
    EXPECT_EQ(gg.plane.y, 1.0f);
    for (int j = 0; j <= 16; ++j)
      for (int i = 0; i <= 16; ++i) {
        const double u = i / 16.0, v = j / 16.0;
        glm::dvec3 ref;
        ASSERT_TRUE(water::grid_point_on_plane(g, u, v, vol.height_m, ref));
        bool clamped = true;
        const glm::vec3 p = shader_point(gg, glm::vec2(float(u), float(v)), clamped);
        ASSERT_FALSE(clamped) << u << " " << v;
        const glm::dvec3 rel = ref - cam.eye;
        // float: relative error of the homogeneous products, amplified by the
        // grazing angle; 1e-3 of the distance (1 mm at 1 m, 1 m at 1 km).
        const double tol = 1e-3 * glm::length(rel) + 1e-4;
        EXPECT_NEAR(p.x, rel.x, tol) << u << " " << v;
        EXPECT_NEAR(p.y, rel.y, 1e-3);
        EXPECT_NEAR(p.z, rel.z, tol) << u << " " << v;
      }
  }
}

TEST(ProjectedGridGpu, InvisibleGridPacksZero) {
  const TestCamera cam = make_camera({0, 5, 0}, 90, 0, 60, 1.0, 0.1, 1000);
  const water::ProjectedGrid g = water::build_projected_grid(cam.view_proj, cam.eye, water::WaterVolume{});
  ASSERT_FALSE(g.visible);
  EXPECT_EQ(water::to_gpu(g, water::WaterVolume{}, cam.eye, {8, 8}).plane.y, 0.0f);
}

} // namespace
} // namespace snell::test_grid
