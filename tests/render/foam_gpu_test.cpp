// Foam from the Jacobian (water.foam, shaders/water_surface.frag) on one
// steep Gerstner wave seen from straight above, against the CPU reference
// (water/gerstner.hpp, double): for each pixel the base point whose displaced
// surface point lies on the pixel's ray is found by fixed-point iteration,
// and its exact Jacobian J decides. The GPU samples J from the wave images at
// four texels a wavelength, bilinearly, which moves J by up to 0.25 of this
// wave's 0.85 swing, so the test keeps clear of the threshold t (the scene's
// water.foam.jacobian, 0.72 by default) by that:
// - where J >= t + 0.25 the pixel is the same as without foam;
// - where J <= t - 0.25 (fully foamed: the ramp is 0.1) it is at least 20% brighter.
// Sums of sines have J = 1 and draw no foam (the pass is specialised without it).
#include "engine/render/renderer.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"
#include "water/gerstner.hpp"
#include "engine/render/water_module.hpp"

#include <cmath>

#include <fmt/format.h>

namespace snell::test {
namespace {

scene::Scene steep_wave(std::vector<std::string> set, int n) {
  const char* text = R"({
    "camera": { "position": [0, 30, 0], "target": [0, 0, 0], "up": [0, 0, 1], "fov_y_deg": 40 },
    "environment": { "type": "sky", "sun_direction": [0.3, 0.8, 0.4] },
    "water": { "model": "gerstner",
               "waves": [ { "amplitude_m": 1.5, "wavelength_m": 10, "direction_deg": 90, "steepness": 0.9 } ] }
  })";
  set.push_back(fmt::format("render.width={}", n));
  set.push_back(fmt::format("render.height={}", n));
  return scene::load_scene_text(text, "steep_wave.json", set);
}

double luminance(const image::FloatImage& img, int x, int y) {
  return 0.2126 * img.at(x, y, 0) + 0.7152 * img.at(x, y, 1) + 0.0722 * img.at(x, y, 2);
}

class FoamGpuTest : public VulkanTest {};

TEST_F(FoamGpuTest, FoamIsWhereTheSurfaceFoldsAndNowhereElse) {
  const int n = 96;
  const scene::Scene s = steep_wave({}, n);
  const auto foam = render::Renderer(ctx(), s).capture(0.0).radiance;
  const auto bare = render::Renderer(ctx(), steep_wave({"water.foam.enabled=false"}, n)).capture(0.0).radiance;
  const auto waves = render::scene_waves(s.water);
  ASSERT_EQ(waves.size(), 1u);
  const auto& c = s.camera;
  int unchanged = 0, foamed = 0;
  double min_j = 1e9, max_j = -1e9;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const glm::dvec3 d = pixel_ray(c.position, c.target, c.up, c.fov_y_deg, n, n, x, y);
      // The base point (x0, z0) whose displaced point lies on the ray.
      double x0 = c.position.x, z0 = c.position.z;
      water::GerstnerPoint p{};
      for (int it = 0; it < 50; ++it) {
        p = water::gerstner_eval(waves, x0, z0, 0.0);
        const double t = (p.position.y - c.position.y) / d.y;  // where the ray is at the point's height
        const glm::dvec3 on_ray = c.position + t * d;
        x0 += on_ray.x - p.position.x;
        z0 += on_ray.z - p.position.z;
      }
      min_j = std::min(min_j, p.jacobian), max_j = std::max(max_j, p.jacobian);
      const double with = luminance(foam, x, y), without = luminance(bare, x, y);
      const double t = s.water.foam_jacobian;
      if (p.jacobian >= t + 0.25) {
        EXPECT_NEAR(with, without, 1e-5 * (1 + without)) << "pixel " << x << "," << y << " J " << p.jacobian;
        ++unchanged;
      } else if (p.jacobian <= t - 0.25) {
        EXPECT_GT(with, 1.2 * without) << "pixel " << x << "," << y << " J " << p.jacobian;
        ++foamed;
      }
    }
  std::printf("J from %.3f to %.3f; %d pixels unchanged (J >= t + 0.25), %d foamed (J <= t - 0.25)\n", min_j, max_j,
              unchanged, foamed);
  EXPECT_GT(unchanged, 1000);
  EXPECT_GT(foamed, 300);
}

TEST_F(FoamGpuTest, SinesNeverFoam) {
  // J = 1 everywhere: the default scene renders the same with foam on and off.
  const auto on = render::Renderer(ctx(), default_scene(64, 36)).capture(0.0).radiance;
  const auto off = render::Renderer(ctx(), default_scene(64, 36, {"water.foam.enabled=false"})).capture(0.0).radiance;
  EXPECT_EQ(on.data, off.data);
}

} // namespace
} // namespace snell::test
