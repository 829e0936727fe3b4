// sphere_in_frustum against points projected by hand: a sphere is visible
// exactly when some point of it projects inside the clip volume, which is
// checked here by sampling the sphere's points (a reference that does not use
// the plane extraction).
#include "engine/render/camera.hpp"
#include "engine/render/cube_camera.hpp"
#include "engine/render/frustum.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>

namespace snell::render {
namespace {

// Whether any of many points on and inside the sphere lands in the clip volume.
bool any_point_inside(const glm::dmat4& vp, const glm::dvec3& c, double r) {
  for (int i = 0; i <= 12; ++i)
    for (int j = 0; j < 24; ++j)
      for (double s : {0.0, 0.5, 1.0}) {
        const double th = M_PI * i / 12, ph = 2 * M_PI * j / 24;
        const glm::dvec3 p = c + s * r * glm::dvec3(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
        const glm::dvec4 q = vp * glm::dvec4(p, 1.0);
        if (q.w > 0 && std::abs(q.x) <= q.w && std::abs(q.y) <= q.w && q.z >= 0 && q.z <= q.w) return true;
      }
  return false;
}

TEST(Frustum, SpheresFarFromTheEdgesAgreeWithTheirPoints) {
  scene::Camera cam;
  cam.position = {1, 2, 3};
  cam.target = {2, 1.5, 9};
  cam.fov_y_deg = 50;
  cam.near = 0.1;
  cam.far = 100;
  const glm::dmat4 vps[2] = {camera_matrices(cam, 16.0 / 9.0).view_proj,
                             cube_face_camera({0, 1, 0}, 3, 0.02, 100).camera.view_proj};
  int in = 0, out = 0;
  for (const glm::dmat4& vp : vps)
    for (int x = -6; x <= 6; ++x)
      for (int y = -3; y <= 3; ++y)
        for (int z = -6; z <= 14; ++z) {
          const glm::dvec3 c(x * 2.5 + 0.3, y * 2.5 + 0.1, z * 2.5 + 0.2);
          const double r = 0.7;
          const bool points = any_point_inside(vp, c, r);
          const bool test = sphere_in_frustum(vp, c, r);
          // Conservative: never false for a sphere with a point inside.
          if (points) {
            EXPECT_TRUE(test) << c.x << " " << c.y << " " << c.z;
          }
          // And exact away from the frustum's corners: a sphere well outside one plane is out.
          if (!points && !sphere_in_frustum(vp, c, 1.5 * r + 0.5)) {
            EXPECT_FALSE(test);
          }
          (test ? in : out)++;
        }
  EXPECT_GT(in, 100);
  EXPECT_GT(out, 1000);
}

TEST(Frustum, BehindTheCameraAndPastFarAreOut) {
  scene::Camera cam;
  cam.position = {0, 0, 0};
  cam.target = {0, 0, 1};
  cam.near = 0.1;
  cam.far = 50;
  const glm::dmat4 vp = camera_matrices(cam, 1.0).view_proj;
  EXPECT_TRUE(sphere_in_frustum(vp, {0, 0, 10}, 0.5));
  EXPECT_FALSE(sphere_in_frustum(vp, {0, 0, -10}, 0.5));
  EXPECT_FALSE(sphere_in_frustum(vp, {0, 0, 60}, 0.5));
  EXPECT_TRUE(sphere_in_frustum(vp, {0, 0, 50.3}, 0.5));  // straddles the far plane
  EXPECT_TRUE(sphere_in_frustum(vp, {0, 0, 0}, 0.5));     // around the eye
}

} // namespace
} // namespace snell::render
