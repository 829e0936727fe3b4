// Distance fog (environment.fog_density; kFog in shaders/object.frag and
// water_surface.frag) against the formula written out here: in a constant environment of
// radiance L (so its mean, the fog's light, is L) a camera 2 m above a large
// opaque plane sees each pixel of the plane at d = 2 / -dir.y along the
// pixel's ray (in double). With fog each such pixel must be
//   U T + L (1 - T),  T = exp(-density d),
// U the same pixel without fog, and the sky must be unchanged; single-sample
// and 4x MSAA (shaded once per pixel, at its centre). Fog adds no pass.
#include "engine/render/renderer.hpp"
#include "tests/render/constant_env.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <cmath>

#include <fmt/format.h>

namespace snell::test::fog {
namespace {

const glm::dvec3 kL{0.2, 0.35, 0.6};

class FogGpuTest : public VulkanTest {
protected:
  scene::Scene make(const std::string& env, std::vector<std::string> set, int w, int h) {
    set.push_back(fmt::format("render.width={}", w));
    set.push_back(fmt::format("render.height={}", h));
    const std::string text = fmt::format(
        R"({{ "camera": {{ "position": [0, 2, 0], "target": [0, 1.2, 10], "fov_y_deg": 50 }},
             "environment": {{ "type": "exr", "path": "{}" }}, "water": {{ "enabled": false }},
             "objects": [ {{ "name": "ground", "shape": "plane", "size": [4000, 4000], "position": [0, 0, 0],
                            "material": {{ "type": "opaque", "base_color": [0.6, 0.5, 0.4], "texture": "checker",
                                           "texture_scale": 400 }} }} ] }})",
        env);
    return scene::load_scene_text(text, "fog.json", set);
  }
};

TEST_F(FogGpuTest, AFoggedPixelIsItsLightAttenuatedPlusTheFogsOverItsDistance) {
  const FunctionEnv env("fog", [](const glm::dvec3&) { return kL; }, 64);
  const int w = 96, h = 64;
  const double density = 0.08;
  // The ground: an object (object.frag), or flat water in its place (water_surface.frag).
  const std::vector<std::string> flat_water = {"objects=[]", "water.enabled=true", "water.model=sines",
                                               R"(water.waves=[{"amplitude_m": 0, "wavelength_m": 10}])"};
  for (const auto& [msaa, ground_is] : std::vector<std::pair<std::string, std::string>>{
           {"render.msaa=1", "object"}, {"render.msaa=4", "object"}, {"render.msaa=1", "water"}}) {
    SCOPED_TRACE(msaa + ", " + ground_is);
    std::vector<std::string> set = {msaa};
    if (ground_is == "water") set.insert(set.end(), flat_water.begin(), flat_water.end());
    const auto clear_s = make(env.path(), set, w, h);
    const auto clear = render::Renderer(ctx(), clear_s).capture(0.0).radiance;
    set.push_back(fmt::format("environment.fog_density={}", density));
    const auto fogged = render::Renderer(ctx(), make(env.path(), set, w, h)).capture(0.0).radiance;
    const auto& c = clear_s.camera;
    size_t ground = 0, sky = 0;
    double worst_ground = 0, worst_sky = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const glm::dvec3 d = pixel_ray(c.position, c.target, c.up, c.fov_y_deg, w, h, x, y);
        // Well inside the plane (a pixel's worth of rays all hit it within 1500 m) or well above the horizon.
        const double dist = d.y < 0 ? c.position.y / -d.y : 1e30;
        if (dist < 1500 && d.y < -0.01) {
          const double t = std::exp(-density * dist);
          for (uint32_t k = 0; k < 3; ++k) {
            const double want = clear.at(x, y, k) * t + kL[k] * (1 - t);
            worst_ground = std::max(worst_ground, std::abs(fogged.at(x, y, k) - want) / want);
          }
          ++ground;
        } else if (d.y > 0.02) {
          for (uint32_t k = 0; k < 3; ++k)
            worst_sky = std::max(worst_sky, double(std::abs(fogged.at(x, y, k) - clear.at(x, y, k))));
          ++sky;
        }
      }
    std::printf("  %s, %s: %zu ground pixels, worst relative error %.3g; %zu sky pixels, worst change %.3g\n",
                msaa.c_str(), ground_is.c_str(), ground, worst_ground, sky, worst_sky);
    EXPECT_GT(ground, 1500u);
    EXPECT_GT(sky, 1000u);
    // The GPU's distance comes from its 32-bit reversed-Z depth (measured 3.7e-6).
    EXPECT_LT(worst_ground, 1e-4);
    EXPECT_EQ(worst_sky, 0.0);
  }
}

TEST_F(FogGpuTest, FogAddsNoPass) {
  const FunctionEnv env("fog_passes", [](const glm::dvec3&) { return kL; }, 16);
  auto names = [&](const std::string& density, const std::string& water) {
    render::Renderer r(ctx(), make(env.path(), {"environment.fog_density=" + density, water}, 32, 24));
    std::vector<std::string> out;
    for (const auto& p : r.capture(0.0).passes) out.push_back(p.name);
    return out;
  };
  for (const char* water : {"water.enabled=false", "water.enabled=true"}) {
    SCOPED_TRACE(water);
    EXPECT_EQ(names("0", water), names("0.05", water));
  }
}

} // namespace
} // namespace snell::test::fog
