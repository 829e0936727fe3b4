// camera_matrices (engine/render/camera.cpp) against known projections:
// right-handed world, +Y up, vertical field of view in degrees, Vulkan clip
// space (y down) and reversed Z (near -> 1, far -> 0). Expected values are
// written out from the definitions, not from the code under test.
#include "engine/render/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace snell::test {
namespace {

glm::dvec3 ndc(const render::CameraMatrices& m, glm::dvec3 p) {
  const glm::dvec4 c = m.view_proj * glm::dvec4(p, 1.0);
  EXPECT_GT(c.w, 0) << "point behind the camera";
  return glm::dvec3(c) / c.w;
}

TEST(Camera, KnownPointsLandOnKnownPixels) {
  scene::Camera cam;
  cam.position = {1, 2, 3};
  cam.target = {1, 2, -7};  // looking along -Z: right is +X, up is +Y
  cam.up = {0, 1, 0};
  cam.fov_y_deg = 60;
  cam.near = 0.5;
  cam.far = 100;
  const double aspect = 16.0 / 9.0;
  const auto m = render::camera_matrices(cam, aspect);
  const double t = std::tan(30.0 * M_PI / 180.0);
  const double d = 10;
  // Straight ahead: the centre of the image.
  auto c = ndc(m, cam.position + glm::dvec3(0, 0, -d));
  EXPECT_NEAR(c.x, 0, 1e-12);
  EXPECT_NEAR(c.y, 0, 1e-12);
  // Half the vertical field of view up: the top edge (Vulkan: y = -1 at the top).
  c = ndc(m, cam.position + glm::dvec3(0, d * t, -d));
  EXPECT_NEAR(c.x, 0, 1e-12);
  EXPECT_NEAR(c.y, -1, 1e-12);
  // Half the horizontal field of view to the right (+X): the right edge.
  c = ndc(m, cam.position + glm::dvec3(d * t * aspect, 0, -d));
  EXPECT_NEAR(c.x, 1, 1e-12);
  EXPECT_NEAR(c.y, 0, 1e-12);
  // A quarter of the way to the lower left.
  c = ndc(m, cam.position + glm::dvec3(-0.25 * d * t * aspect, -0.5 * d * t, -d));
  EXPECT_NEAR(c.x, -0.25, 1e-12);
  EXPECT_NEAR(c.y, 0.5, 1e-12);
  // Reversed Z: near plane -> 1, far plane -> 0, in between near (f - d) / ((f - n) d).
  EXPECT_NEAR(ndc(m, cam.position + glm::dvec3(0, 0, -cam.near)).z, 1, 1e-12);
  EXPECT_NEAR(ndc(m, cam.position + glm::dvec3(0, 0, -cam.far)).z, 0, 1e-12);
  EXPECT_NEAR(c.z, cam.near * (cam.far - d) / ((cam.far - cam.near) * d), 1e-12);
  EXPECT_NEAR(glm::length(m.forward - glm::dvec3(0, 0, -1)), 0, 1e-15);
}

TEST(Camera, LookingDownPlusXWithRightHandedAxes) {
  // Looking along +X with +Y up, right-handed: the right of the image is +Z.
  scene::Camera cam;
  cam.position = {0, 0, 0};
  cam.target = {5, 0, 0};
  cam.up = {0, 1, 0};
  cam.fov_y_deg = 90;
  const auto m = render::camera_matrices(cam, 1.0);
  EXPECT_NEAR(ndc(m, {4, 0, 4}).x, 1, 1e-12);    // 45 deg toward +Z: right edge
  EXPECT_NEAR(ndc(m, {4, 0, -4}).x, -1, 1e-12);  // toward -Z: left edge
  EXPECT_NEAR(ndc(m, {4, 4, 0}).y, -1, 1e-12);   // up: top edge
}

} // namespace
} // namespace snell::test
