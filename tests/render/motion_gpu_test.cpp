// objects.N.motion in the frame: a ball moving at a velocity, and one going
// round a path, are drawn where engine/scene/motion.hpp puts them at the
// frame's time: the centroid of the pixels they cover lands within a pixel
// of their centre projected by the camera (in double, here).
#include "engine/render/camera.hpp"
#include "engine/render/renderer.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <cmath>

namespace snell::test {
namespace {

scene::Scene stage(bool with_ball, const scene::Motion& motion) {
  scene::Scene s;
  s.render.width = 160, s.render.height = 96;
  s.water.model = scene::Water::Model::None;
  s.water.enabled = false;
  s.camera.position = {0, 0, -10};
  s.camera.target = {0, 0, 0};
  if (with_ball) {
    scene::Object ball;
    ball.radius = 0.5;
    ball.position = {-1, 0.5, 0};
    ball.motion = motion;
    s.objects.push_back(ball);
  }
  return s;
}

// Centroid (pixel centres) of the pixels where `a` and `b` differ.
glm::dvec2 centroid_of_difference(const image::FloatImage& a, const image::FloatImage& b) {
  glm::dvec2 sum(0);
  double n = 0;
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = 0; x < a.width; ++x) {
      double d = 0;
      for (uint32_t c = 0; c < 3; ++c) d += std::abs(a.at(x, y, c) - b.at(x, y, c));
      if (d > 1e-3) sum += glm::dvec2(x + 0.5, y + 0.5), n += 1;
    }
  return n > 0 ? sum / n : glm::dvec2(-1);
}

glm::dvec2 projected(const scene::Scene& s, glm::dvec3 p) {
  const auto cam = render::camera_matrices(s.camera, double(s.render.width) / s.render.height);
  const glm::dvec4 c = cam.view_proj * glm::dvec4(p, 1.0);
  return {(c.x / c.w * 0.5 + 0.5) * s.render.width, (c.y / c.w * 0.5 + 0.5) * s.render.height};
}

class MotionGpuTest : public VulkanTest {};

TEST_F(MotionGpuTest, MovingObjectsAreDrawnWhereTheirMotionPutsThem) {
  scene::Motion velocity;
  velocity.velocity = {1.5, -0.5, 0};
  scene::Motion path;
  path.path = {{0, 0, 0}, {2, 0, 0}, {2, -1, 0}};  // perimeter 2 + 1 + sqrt 5
  path.speed_mps = 1.0;
  render::Renderer empty(ctx(), stage(false, {}));
  const auto sky = empty.capture(0.0).radiance;
  for (const auto& [motion, t, at] : {std::tuple{velocity, 1.2, glm::dvec3(0.8, -0.1, 0)},
                                       std::tuple{path, 2.5, glm::dvec3(1, 0, 0)},     // 0.5 m down the second side
                                       std::tuple{path, 0.5, glm::dvec3(-0.5, 0.5, 0)}}) {
    const scene::Scene s = stage(true, motion);
    render::Renderer r(ctx(), s);
    const glm::dvec2 got = centroid_of_difference(r.capture(t).radiance, sky);
    const glm::dvec2 want = projected(s, at);
    EXPECT_NEAR(got.x, want.x, 1.0) << "t = " << t;
    EXPECT_NEAR(got.y, want.y, 1.0) << "t = " << t;
  }
}

} // namespace
} // namespace snell::test
