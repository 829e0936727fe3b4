// environment.parameterization on the GPU: reflections sampled from the
// sphere, dual-paraboloid and lat-long maps match the CPU's own lookup of the
// same map (engine/render/env_param.cpp, sample_env_param_bilinear) pixel by
// pixel. The shader's direction -> texel code (shaders/env_param.glsl) is
// separate from the CPU's.
//
// Flat water under the analytic sky with the sun off, seen from above at an
// angle, and the Cg Fresnel form with bias 1 and scale 0: F = 1, so each water
// pixel is exactly the environment along its mirror direction.
// Tolerance: 2e-3 relative (the GPU's bilinear weights are quantised; the
// measured worst is printed).
#include "engine/render/env_param.hpp"
#include "engine/render/renderer.hpp"
#include "engine/render/sky_model.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <glm/geometric.hpp>

#include <cmath>

namespace snell::test {
namespace {

class EnvParamGpuTest : public VulkanTest {};

TEST_F(EnvParamGpuTest, ReflectionsSampleTheNamedMap) {
  constexpr int kW = 96, kH = 64;
  const glm::dvec3 eye{0, 10, 0}, target{0, 0, 20}, up{0, 1, 0};
  const double fov = 80;
  const glm::dvec3 sun = glm::normalize(glm::dvec3(0.3, 0.5, 0.8));
  const render::SkyParams sky{sun, 3.0};
  for (const char* name : {"sphere", "dual-paraboloid", "latlong"}) {
    SCOPED_TRACE(name);
    render::Renderer r(ctx(), default_scene(kW, kH, {"water.waves=[]", "environment.type=sky",
                                                    "environment.sun_direction=[0.3,0.5,0.8]",
                                                    "environment.sun_intensity=0", "environment.turbidity=3",
                                                    std::string("environment.parameterization=") + name,
                                                    "environment.map_kib=1024", "techniques.fresnel=cg",
                                                    "techniques.cg.bias=1", "techniques.cg.scale=0",
                                                    "camera.position=[0,10,0]", "camera.target=[0,0,20]",
                                                    "camera.fov_y_deg=80"}));
    const auto img = r.capture(0.0).radiance;
    const auto param = std::string(name) == "sphere"            ? render::EnvParam::Sphere
                       : std::string(name) == "dual-paraboloid" ? render::EnvParam::DualParaboloid
                                                                : render::EnvParam::LatLong;
    const auto map = render::build_env_param_map(param, 1024 * 1024,
                                                 [&](const glm::dvec3& d) { return render::sky_radiance(sky, d); });
    double worst = 0;
    int water = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const glm::dvec3 d = pixel_ray(eye, target, up, fov, kW, kH, x, y);
        if (d.y > -0.02) continue;  // sky, or the water too near the horizon to pin a pixel
        const glm::dvec3 expected = render::sample_env_param_bilinear(map, {d.x, -d.y, d.z});
        for (int c = 0; c < 3; ++c)
          worst = std::max(worst, std::abs(img.at(x, y, c) - expected[c]) / std::max(expected[c], 1e-3));
        ++water;
      }
    std::printf("  %-16s %d water pixels, worst relative difference %.2e\n", name, water, worst);
    ASSERT_GT(water, kW * kH / 3);
    EXPECT_LE(worst, 2e-3);
  }
}

} // namespace
} // namespace snell::test
