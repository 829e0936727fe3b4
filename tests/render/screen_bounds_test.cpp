// The screen bounds a planar mirror's view is scissored to
// (engine/render/screen_bounds.cpp): every pixel whose ray (pixel_ray,
// written out from the definitions, not the renderer's matrices) meets a
// quad in double lies inside the bounds of the quad's projected corners,
// which are tight to within the pixel of margin; a quad off the screen gives
// an empty rectangle, and one reaching behind the eye none (all of it).
#include "engine/render/camera.hpp"
#include "engine/render/screen_bounds.hpp"
#include "tests/render/render_test_util.hpp"

#include <gtest/gtest.h>

namespace snell::render {
namespace {

constexpr int kW = 160, kH = 120;

scene::Camera camera() {
  scene::Camera c;
  c.position = {1.5, 1.0, -6.0};
  c.target = {0.0, 0.3, 2.0};
  c.fov_y_deg = 45;
  return c;
}

// A rectangle: centre, two orthogonal half-edge vectors.
struct Quad {
  glm::dvec3 c, u, v;
  std::vector<glm::dvec3> corners() const { return {c - u - v, c + u - v, c + u + v, c - u + v}; }
  bool hit(glm::dvec3 o, glm::dvec3 d) const {
    const glm::dvec3 n = glm::cross(u, v);
    const double t = glm::dot(c - o, n) / glm::dot(d, n);
    if (!(t > 0)) return false;
    const glm::dvec3 q = o + t * d - c;
    return std::abs(glm::dot(q, u)) <= glm::dot(u, u) && std::abs(glm::dot(q, v)) <= glm::dot(v, v);
  }
};

TEST(ScreenBounds, HoldEveryPixelTheQuadCoversAndNoMore) {
  const scene::Camera c = camera();
  const CameraMatrices m = camera_matrices(c, double(kW) / kH);
  // Tilted quads: the harbor's panel, one seen edge-on, one near the eye.
  for (const Quad& q : {Quad{{0, 0.6, 2}, {1.5, 0, 0}, {0, 1.2, 0}}, Quad{{0.6, 1.1, 4}, {1.16, 0, -0.31}, {0, 0.9, 0}},
                        Quad{{-0.5, 0.2, 0}, {0.3, 0.1, 0.2}, {0, 0.4, -0.2}}, Quad{{1.4, 0.9, -5.5}, {0.2, 0, 0}, {0, 0.2, 0.1}}}) {
    const auto r = screen_bounds(m.view_proj, q.corners(), kW, kH);
    ASSERT_TRUE(r.has_value());
    int x0 = kW, y0 = kH, x1 = -1, y1 = -1, n = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)
        if (q.hit(c.position, test::pixel_ray(c.position, c.target, c.up, c.fov_y_deg, kW, kH, x, y))) {
          ++n;
          EXPECT_TRUE(uint32_t(x) >= r->x && uint32_t(x) < r->x + r->width && uint32_t(y) >= r->y &&
                      uint32_t(y) < r->y + r->height)
              << x << "," << y;
          x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
    std::printf("  %d pixels in [%d, %d] x [%d, %d]; bounds x %u + %u, y %u + %u\n", n, x0, x1, y0, y1, r->x, r->width,
                r->y, r->height);
    ASSERT_GT(n, 0);
    // Tight for a quad wholly on screen: at most the margin and a pixel of
    // rounding past the covered pixels. (Past the screen's edge the hull's
    // bounds are those of its off-screen part too.)
    if (x0 > 0 && y0 > 0 && x1 < kW - 1 && y1 < kH - 1) {
      EXPECT_GE(int(r->x), x0 - 3);
      EXPECT_GE(int(r->y), y0 - 3);
      EXPECT_LE(int(r->x + r->width), x1 + 4);
      EXPECT_LE(int(r->y + r->height), y1 + 4);
    }
  }
}

TEST(ScreenBounds, OffScreenIsEmptyAndBehindTheEyeIsEverything) {
  const scene::Camera c = camera();
  const CameraMatrices m = camera_matrices(c, double(kW) / kH);
  // Far to the camera's left (its right is -x here: it looks along +z from x = 1.5).
  const auto off = screen_bounds(m.view_proj, Quad{{30, 0.5, 0}, {0.5, 0, 0}, {0, 0.5, 0}}.corners(), kW, kH);
  ASSERT_TRUE(off.has_value());
  EXPECT_EQ(off->width * off->height, 0u);
  // Reaching past the eye's plane.
  EXPECT_FALSE(screen_bounds(m.view_proj, Quad{{1.5, 0.5, -6}, {0, 0, 1}, {0, 0.5, 0}}.corners(), kW, kH).has_value());
}

} // namespace
} // namespace snell::render
