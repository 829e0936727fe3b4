// The GGX-prefiltered environment cube (compute, Hammersley importance
// sampling) against a CPU reference of the integral it estimates, written
// here: for a texel direction n, with v = n,
//   P(n) = int L(l) (n.l) D(h) dl / int (n.l) D(h) dl,  h = normalize(n + l),
// by a midpoint quadrature about n. The environment is smooth and known in
// closed form. Tolerance 2% relative: 256 samples per texel, bilinear lookups
// of the 64-texel source, half-float storage (the measured worst is printed).
#include "engine/render/env_cube.hpp"
#include "engine/render/executor.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/graph_import.hpp"
#include "engine/render/objects_module.hpp"
#include "engine/render/renderer.hpp"
#include "engine/render/upload.hpp"
#include "engine/scene/scene.hpp"
#include "tests/render/image_readback.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

namespace snell::test {
namespace {
constexpr double kPi = std::numbers::pi;

glm::dvec3 sky(const glm::dvec3& d) {  // smooth, not in low SH bands alone
  const double up = std::max(d.y, 0.0);
  return {0.2 + 2.0 * up * up, 0.3 + 0.5 * std::abs(d.x), 0.1 + 0.4 * (1.0 + d.z) * (1.0 + d.z)};
}

glm::dvec3 reference(const glm::dvec3& n, double roughness) {
  const double a = roughness * roughness, a2 = a * a;
  const glm::dvec3 up = std::abs(n.y) < 0.999 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
  const glm::dvec3 tx = glm::normalize(glm::cross(up, n)), ty = glm::cross(n, tx);
  const int nt = 400, np = 200;
  glm::dvec3 sum(0.0);
  double wsum = 0;
  for (int i = 0; i < nt; ++i) {
    const double th = (i + 0.5) * (kPi / 2) / nt;
    for (int j = 0; j < np; ++j) {
      const double ph = (j + 0.5) * 2 * kPi / np;
      const glm::dvec3 l = tx * (std::sin(th) * std::cos(ph)) + ty * (std::sin(th) * std::sin(ph)) + n * std::cos(th);
      const double nh = std::cos(th / 2);  // h bisects n and l
      const double dd = nh * nh * (a2 - 1) + 1, d = a2 / (kPi * dd * dd);
      const double w = std::cos(th) * d * std::sin(th);
      sum += sky(l) * w;
      wsum += w;
    }
  }
  return sum / wsum;
}

class PrefilterGpuTest : public VulkanTest {};

TEST_F(PrefilterGpuTest, EachMipIsTheGgxLobeIntegralOfItsRoughness) {
  const render::CubeFaces cube = render::cube_from_radiance(64, sky);
  render::Executor executor(ctx());
  vk::ImageSpec spec{VK_FORMAT_R32G32B32A32_SFLOAT, cube.size, cube.size, 6, 1, VK_SAMPLE_COUNT_1_BIT, true,
                     VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT};
  vk::Image env(ctx(), spec, "test environment");
  render::upload_image(ctx(), executor, env, cube.rgba.data(), cube.rgba.size() * sizeof(float),
                       render::kSampledInFragment);
  auto sampler = vk::make_sampler(ctx(), "clamp", VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
  const vk::Image pre = render::prefilter_environment(ctx(), executor, env, sampler.get());
  const auto& ps = pre.spec();
  ASSERT_EQ(ps.width, 64u);
  ASSERT_EQ(ps.mips, render::ObjectsModule::kPrefilterMips);

  double worst = 0;
  for (uint32_t m = 0; m < ps.mips; ++m) {
    const uint32_t size = ps.width >> m;
    const double roughness = double(m) / (ps.mips - 1);
    const std::vector<uint8_t> texels = read_mip(ctx(), executor, pre, m, 8);  // RGBA16F
    const auto* half = reinterpret_cast<const uint16_t*>(texels.data());
    // A spread of texels on every face (all of them on the small mips).
    const uint32_t step = std::max(1u, size / 4);
    for (uint32_t f = 0; f < 6; ++f)
      for (uint32_t y = step / 2; y < size; y += step)
        for (uint32_t x = step / 2; x < size; x += step) {
          const glm::dvec3 n = glm::normalize(render::vulkan_cube_direction(f, (x + 0.5) / size, (y + 0.5) / size));
          const glm::dvec3 want = m == 0 ? sky(n) : reference(n, roughness);
          const uint16_t* t = half + ((size_t(f) * size + y) * size + x) * 4;
          for (int c = 0; c < 3; ++c) {
            const double got = glm::unpackHalf1x16(t[c]);
            const double e = std::abs(got - want[c]) / want[c];
            worst = std::max(worst, e);
            EXPECT_LT(e, 0.02) << "mip " << m << " face " << f << " texel " << x << "," << y << " channel " << c
                               << ": " << got << " vs " << want[c];
          }
        }
  }
  std::printf("  worst relative difference %.2e\n", worst);
}

size_t prefilter_passes(render::Renderer& r) {
  const auto f = r.build_frame(0.0, true, std::nullopt);
  return size_t(std::count_if(f.compiled.passes.begin(), f.compiled.passes.end(),
                              [](const auto& p) { return p.name.rfind("env_prefilter_mip", 0) == 0; }));
}

// In the renderer the prefiltered cube is graph history: the frames until
// one is submitted whole filter it (one pass per mip), later frames read it
// as that frame left it, and the image stays what it was.
TEST_F(PrefilterGpuTest, TheRendererFiltersOnceAndReadsTheResultAsHistory) {
  const scene::Scene s = scene::load_scene_text(R"({
    "camera": { "position": [0, 1, -4], "target": [0, 1, 0], "fov_y_deg": 40 },
    "environment": { "type": "sky", "sun_direction": [0.3, 0.5, -0.8], "turbidity": 3 },
    "water": { "model": "none" },
    "render": { "width": 96, "height": 64 },
    "objects": [ { "name": "ball", "shape": "sphere", "radius": 1, "position": [0, 1, 0],
                   "material": { "type": "metal", "metal": "gold", "roughness": 0.5 } } ]
  })", "rough_gold.json");
  render::Renderer r(ctx(), s);
  EXPECT_EQ(prefilter_passes(r), render::ObjectsModule::kPrefilterMips);
  EXPECT_EQ(prefilter_passes(r), render::ObjectsModule::kPrefilterMips) << "a frame only built filtered nothing";
  const auto first = r.capture(0.0).radiance;
  EXPECT_EQ(prefilter_passes(r), 0u);
  const auto second = r.capture(0.0).radiance;
  ASSERT_EQ(first.data.size(), second.data.size());
  size_t differ = 0;
  for (size_t i = 0; i < first.data.size(); ++i) differ += first.data[i] != second.data[i];
  EXPECT_EQ(differ, 0u) << "the second frame reads the cube the first filtered";
  // The gold reflects the filtered sky (the goldens check how): the frame is not black.
  double sum = 0;
  for (size_t i = 0; i < first.data.size(); ++i) sum += first.data[i];
  EXPECT_GT(sum, 0.0);
}

} // namespace
} // namespace snell::test
