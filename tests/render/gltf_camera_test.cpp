// camera.gltf_object: a glTF camera through the object's and the camera
// node's transforms becomes the scene camera (CPU; the expected values are
// written out from the transforms).
#include "engine/render/gltf_objects.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace snell::render {
namespace {

TEST(GltfCamera, ThroughTheObjectAndNodeTransforms) {
  scene::Object o;
  o.shape = scene::Object::Shape::Gltf;
  o.position = {10, 0, 0};
  o.rotation_deg = {0, 90, 0};  // model -Z (a glTF camera's view) turns to -X
  o.scale = 2.0;
  gltf::Camera c;
  c.world = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 1, 3));  // 3 m along model +Z, 1 up
  c.yfov_rad = 0.5;
  c.znear = 0.05;
  c.zfar = 0;  // infinite: the base's far stays
  scene::Camera base;
  base.far = 777;
  const scene::Camera s = scene_camera_from_gltf(o, c, base);
  // (0, 1, 3) scaled by 2 is (0, 2, 6); +Z turned 90 deg about +Y is +X: (6, 2, 0); plus (10, 0, 0).
  EXPECT_NEAR(s.position.x, 16, 1e-12);
  EXPECT_NEAR(s.position.y, 2, 1e-12);
  EXPECT_NEAR(s.position.z, 0, 1e-12);
  const glm::dvec3 forward = s.target - s.position;
  EXPECT_NEAR(forward.x, -1, 1e-12);
  EXPECT_NEAR(forward.z, 0, 1e-12);
  EXPECT_NEAR(s.up.y, 1, 1e-12);
  EXPECT_NEAR(s.fov_y_deg, 0.5 * 180 / M_PI, 1e-12);
  EXPECT_NEAR(s.near, 0.1, 1e-12);
  EXPECT_EQ(s.far, 777);
  EXPECT_TRUE(s.gltf_object.empty());
}

} // namespace
} // namespace snell::render
