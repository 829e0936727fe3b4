// Mirrored views (engine/render/mirror.cpp): the reflection matrix keeps the
// plane's points, reverses the side of every other point and the winding of
// every triangle (determinant -1), and is its own inverse; the oblique
// projection (Lengyel 2005, for reversed-Z Vulkan clip space) puts the near
// plane on the mirror, so that points behind the mirror are clipped (z > w),
// points on it land at the near depth (z = w) and points in front that the
// original frustum held stay inside, in depth order along each ray.
#include "engine/render/mirror.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

namespace snell::render {
namespace {

scene::Camera test_camera() {
  scene::Camera c;
  c.position = {2.0, 3.0, 8.0};
  c.target = {0.0, 0.5, 0.0};
  c.up = {0, 1, 0};
  c.fov_y_deg = 60;
  c.near = 0.1;
  c.far = 200;
  return c;
}

glm::dvec3 apply(const glm::dmat4& m, const glm::dvec3& p) { return glm::dvec3(m * glm::dvec4(p, 1.0)); }

TEST(Mirror, ReflectionKeepsThePlaneAndFlipsWinding) {
  const Plane p{glm::normalize(glm::dvec3(0.2, 1.0, -0.1)), 0.7};
  const glm::dmat4 r = reflection_matrix(p);
  EXPECT_NEAR(glm::determinant(r), -1.0, 1e-12);
  // Points on the plane stay; others land on the other side at the same distance.
  const glm::dvec3 t1 = glm::normalize(glm::cross(p.normal, glm::dvec3(1, 0, 0)));
  const glm::dvec3 t2 = glm::cross(p.normal, t1);
  for (double a : {-3.0, 0.0, 2.5})
    for (double b : {-1.0, 4.0}) {
      const glm::dvec3 on = p.offset * p.normal + a * t1 + b * t2;
      EXPECT_NEAR(glm::length(apply(r, on) - on), 0.0, 1e-12);
      const glm::dvec3 off = on + 1.3 * p.normal;
      EXPECT_NEAR(glm::dot(p.normal, apply(r, off)) - p.offset, -1.3, 1e-12);
      EXPECT_NEAR(glm::length(apply(r, apply(r, off)) - off), 0.0, 1e-12);  // an involution
    }
  // A triangle's winding turns around: the reflected triangle's geometric
  // normal (by its vertex order) is minus the reflection of the original's.
  const glm::dvec3 a(0, 2, 0), b(1, 2.3, 0), c(0, 2, 1);
  const glm::dvec3 normal = glm::cross(b - a, c - a);
  const glm::dvec3 reflected_normal = glm::dvec3(r * glm::dvec4(normal, 0.0));
  const glm::dvec3 after = glm::cross(apply(r, b) - apply(r, a), apply(r, c) - apply(r, a));
  EXPECT_NEAR(glm::length(after + reflected_normal), 0.0, 1e-12);
}

TEST(Mirror, MirroredCameraSeesTheReflectionWhereTheMirrorShowsIt) {
  const auto cam = camera_matrices(test_camera(), 16.0 / 9.0);
  const Plane water{{0, 1, 0}, 0.0};
  const auto m = mirrored_camera(cam, water);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->position.y, -3.0, 1e-12);
  EXPECT_NEAR(m->forward.y, -cam.forward.y, 1e-12);
  // A point P above the water appears in the mirror where the ray from the
  // camera to its mirror image R(P) crosses the water: the mirrored view puts
  // P at the screen position of R(P) in the real view.
  const glm::dvec3 P(0.5, 1.2, -1.0);
  const glm::dvec3 RP(P.x, -P.y, P.z);
  const glm::dvec4 real = cam.view_proj * glm::dvec4(RP, 1.0);
  const glm::dvec4 mir = m->view_proj * glm::dvec4(P, 1.0);
  EXPECT_NEAR(mir.x / mir.w, real.x / real.w, 1e-9);
  EXPECT_NEAR(mir.y / mir.w, real.y / real.w, 1e-9);
}

TEST(Mirror, ObliqueNearPlaneClipsWhatIsBehindTheMirror) {
  const auto cam = camera_matrices(test_camera(), 16.0 / 9.0);
  const Plane water{{0, 1, 0}, 0.25};
  const auto m = mirrored_camera(cam, water);
  ASSERT_TRUE(m);
  // x, y and w rows are the original projection's.
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(m->proj[c][0], cam.proj[c][0]);
    EXPECT_EQ(m->proj[c][1], cam.proj[c][1]);
    EXPECT_EQ(m->proj[c][3], cam.proj[c][3]);
  }
  int behind = 0, on = 0, front = 0;
  for (int i = -6; i <= 6; ++i)
    for (int k = -20; k <= 2; ++k)
      for (double y : {-2.0, -0.3, -0.01, 0.0, 0.01, 0.5, 2.0, 6.0}) {
        const glm::dvec3 p(i * 0.8, water.offset + y, k * 0.9);
        const glm::dvec4 c = m->view_proj * glm::dvec4(p, 1.0);
        const glm::dvec4 c0 = cam.proj * m->view * glm::dvec4(p, 1.0);  // unclipped mirrored view
        if (c.w <= 0 || std::abs(c.x) > c.w || std::abs(c.y) > c.w) continue;  // outside the sides
        if (!(c0.z >= 0 && c0.z <= c0.w)) continue;  // outside the original depth range
        const double z = c.z / c.w;
        if (y < 0) {
          EXPECT_GT(z, 1.0) << "behind the mirror at " << p.x << ", " << p.y << ", " << p.z;
          ++behind;
        } else if (y == 0) {
          EXPECT_NEAR(z, 1.0, 1e-9);
          ++on;
        } else if (c0.w < 0.5 * 200) {  // in front, not near the far corners Lengyel's tilt may clip
          EXPECT_GE(z, 0.0);
          EXPECT_LT(z, 1.0);
          ++front;
        }
      }
  EXPECT_GT(behind, 50);
  EXPECT_GT(on, 10);
  EXPECT_GT(front, 50);
  // Depth keeps its order along a ray in front of the mirror (nearer = larger z, reversed Z).
  const glm::dvec3 eye = m->position, dir = glm::normalize(glm::dvec3(0.1, 1.0, -0.6));
  double last = 2.0;
  for (double t = 3.5; t < 60; t += 2.0) {
    const glm::dvec4 c = m->view_proj * glm::dvec4(eye + t * dir, 1.0);
    if (glm::dot(eye + t * dir, water.normal) < water.offset) continue;
    EXPECT_LT(c.z / c.w, last) << t;
    last = c.z / c.w;
  }
}

TEST(Mirror, NothingToDrawFromBehindTheMirror) {
  scene::Camera c = test_camera();
  c.position.y = -1.0;  // under the water, looking at its underside
  const auto cam = camera_matrices(c, 1.0);
  EXPECT_FALSE(mirrored_camera(cam, Plane{{0, 1, 0}, 0.0}));
}

TEST(Mirror, ClippedCameraKeepsOnlyWhatIsBelowTheWater) {
  const auto cam = camera_matrices(test_camera(), 16.0 / 9.0);
  const Plane below{{0, -1, 0}, -0.25};  // keeps y < 0.25
  const auto m = clipped_camera(cam, below);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->view, cam.view);
  int clipped = 0, kept = 0;
  for (int i = -6; i <= 6; ++i)
    for (int k = -20; k <= 2; ++k)
      for (double y : {-3.0, -0.5, 0.2, 0.3, 1.0, 2.0}) {
        const glm::dvec4 c = m->view_proj * glm::dvec4(i * 0.8, y, k * 0.9, 1.0);
        const glm::dvec4 c0 = cam.view_proj * glm::dvec4(i * 0.8, y, k * 0.9, 1.0);
        if (c.w <= 0 || std::abs(c.x) > c.w || std::abs(c.y) > c.w || !(c0.z >= 0 && c0.z <= c0.w)) continue;
        if (y > 0.25) {
          EXPECT_GT(c.z / c.w, 1.0) << i << " " << y << " " << k;
          ++clipped;
        } else if (c0.w < 100) {
          EXPECT_GE(c.z / c.w, 0.0);
          EXPECT_LT(c.z / c.w, 1.0);
          ++kept;
        }
      }
  EXPECT_GT(clipped, 50);
  EXPECT_GT(kept, 50);
  // From under the water there is nothing to clip this way.
  scene::Camera under = test_camera();
  under.position.y = -1.0;
  EXPECT_FALSE(clipped_camera(camera_matrices(under, 1.0), below));
}

} // namespace
} // namespace snell::render
