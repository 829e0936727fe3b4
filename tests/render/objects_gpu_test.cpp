// Objects on the GPU against references written here:
// - shading in a constant environment L (no sun), where the split sum is
//   exact: a mirror returns L; a metal L (F0 A + B) with Schlick and
//   L F(n.v) (A + B) with the exact conductor Fresnel (engine/optics); an
//   opaque dielectric adds albedo (1 - F) L. A and B from the quadrature of
//   tests/render/ggx_reference.hpp, n.v per pixel from a CPU ray-sphere hit.
//   Tolerance 1%: the 32 x 32 BRDF table's bilinear lookup and the half-float
//   prefiltered cube (the measured worst is printed).
// - the water and an object depth-test against each other both ways.
// - a scene without objects schedules exactly the passes it did before them.
#include "engine/optics/fresnel.hpp"
#include "engine/objects/material_params.hpp"
#include "engine/render/renderer.hpp"
#include "tests/render/constant_env.hpp"
#include "tests/render/ggx_reference.hpp"
#include "tests/render/ray_sphere.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <cmath>
#include <optional>

namespace snell::test {
namespace {

constexpr int kW = 48, kH = 48;
const glm::dvec3 kL(0.6, 0.8, 1.0);

class ObjectsGpuTest : public VulkanTest {};

TEST_F(ObjectsGpuTest, ShadingInAConstantEnvironmentMatchesTheLobeIntegral) {
  ConstantEnv env("objects_constant", kL);
  const glm::dvec3 eye(0, 0, -4), target(0, 0, 0), up(0, 1, 0);
  const double fov = 20;
  struct Case {
    std::string name;
    std::vector<std::string> set;
  };
  const std::vector<Case> cases = {
      {"mirror", {"objects.0.material.type=mirror"}},
      {"gold schlick", {"objects.0.material.type=metal", "objects.0.material.metal=gold", "objects.0.material.roughness=0.5"}},
      {"copper exact", {"objects.0.material.type=metal", "objects.0.material.metal=copper",
                        "objects.0.material.roughness=0.7", "techniques.fresnel=exact"}},
      {"white opaque", {"objects.0.material.base_color=[0.9,0.9,0.9]", "objects.0.material.roughness=1"}},
  };
  double worst = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    std::vector<std::string> set = {"environment.type=exr", "environment.path=" + env.path(), "water.model=none",
                                    "objects.0.radius=1", "camera.position=[0,0,-4]", "camera.target=[0,0,0]",
                                    "camera.fov_y_deg=20"};
    set.insert(set.end(), c.set.begin(), c.set.end());
    const scene::Scene s = default_scene(kW, kH, set);
    render::Renderer r(ctx(), s);
    const auto img = r.capture(0.0).radiance;
    const gpu::ObjectGpu o = objects::object_gpu(s.objects[0]);
    const double rough = o.f0.w;
    int tested = 0;
    for (int y = kH / 2 - 6; y <= kH / 2 + 6; y += 3)
      for (int x = kW / 2 - 6; x <= kW / 2 + 6; x += 3) {
        const glm::dvec3 d = pixel_ray(eye, target, up, fov, kW, kH, x, y);
        const auto t = hit_sphere(eye, d, {0, 0, 0}, 1.0);
        ASSERT_TRUE(t.has_value());
        const glm::dvec3 n = glm::normalize(eye + d * *t);
        const double nv = glm::dot(n, -d);
        glm::dvec3 want;
        if (o.kind.x == SNELL_MAT_MIRROR) {
          want = kL;
        } else {
          const glm::dvec2 ab = ggx_lobe_albedo(nv, rough, 600, 300);
          for (int ch = 0; ch < 3; ++ch) {
            double spec;
            if (o.kind.x == SNELL_MAT_METAL && s.techniques.fresnel == scene::Techniques::Fresnel::Exact)
              spec = optics::fresnel_exact(nv, {double(o.ior_n[ch]), double(o.ior_k[ch])}) * (ab.x + ab.y);
            else
              spec = o.f0[ch] * ab.x + ab.y;
            const double diffuse = o.kind.x == SNELL_MAT_OPAQUE
                                       ? s.objects[0].material.base_color[ch] *
                                             (1.0 - optics::fresnel_schlick(nv, o.f0[ch]))
                                       : 0.0;
            want[ch] = kL[ch] * (spec + diffuse);
          }
        }
        for (int ch = 0; ch < 3; ++ch) {
          const double e = std::abs(img.at(x, y, ch) - want[ch]) / want[ch];
          worst = std::max(worst, e);
          EXPECT_LT(e, 0.01) << "pixel " << x << "," << y << " n.v " << nv << " channel " << ch << ": "
                             << img.at(x, y, ch) << " vs " << want[ch];
        }
        ++tested;
      }
    EXPECT_EQ(tested, 25);
  }
  std::printf("  worst relative difference %.2e\n", worst);
}

// A mirror sphere half under flat water. Where the ray meets the sphere
// first the pixel is the mirror's L; where it meets the water first, with the
// sphere behind, it is water (not L). Pixels near an edge (a neighbour of the
// other kind) are left out.
TEST_F(ObjectsGpuTest, WaterAndObjectsDepthTestBothWays) {
  ConstantEnv env("objects_water", kL);
  const glm::dvec3 eye(0, 1.2, -5), target(0, 0, 0), up(0, 1, 0);
  const double fov = 40;
  const scene::Scene s = default_scene(kW, kH, {"environment.type=exr", "environment.path=" + env.path(),
                                                "water.waves=[]", "objects.0.radius=1",
                                                "objects.0.material.type=mirror", "camera.position=[0,1.2,-5]",
                                                "camera.target=[0,0,0]", "camera.fov_y_deg=40"});
  render::Renderer r(ctx(), s);
  const auto img = r.capture(0.0).radiance;
  enum Kind { kObject, kWaterOverObject, kOther };
  auto kind = [&](int x, int y) {
    const glm::dvec3 d = pixel_ray(eye, target, up, fov, kW, kH, x, y);
    const auto ts = hit_sphere(eye, d, {0, 0, 0}, 1.0);
    const double tw = d.y < 0 ? -eye.y / d.y : 1e30;
    if (ts && *ts < tw) return kObject;
    if (ts && tw < *ts) return kWaterOverObject;
    return kOther;
  };
  int objects = 0, hidden = 0;
  for (int y = 1; y + 1 < kH; ++y)
    for (int x = 1; x + 1 < kW; ++x) {
      const Kind k = kind(x, y);
      if (k == kOther) continue;
      bool interior = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) interior = interior && kind(x + dx, y + dy) == k;
      if (!interior) continue;
      double diff = 0;
      for (int c = 0; c < 3; ++c) diff = std::max(diff, std::abs(img.at(x, y, c) - kL[c]));
      if (k == kObject) {
        EXPECT_LT(diff, 2e-3) << "object pixel " << x << "," << y;
        ++objects;
      } else {
        EXPECT_GT(diff, 0.05) << "water pixel over the sphere " << x << "," << y << " shows the sphere";
        ++hidden;
      }
    }
  std::printf("  %d object pixels, %d water pixels in front of the sphere\n", objects, hidden);
  EXPECT_GT(objects, 50);
  EXPECT_GT(hidden, 20);
}

std::vector<std::string> pass_names(const render::FrameCapture& f) {
  std::vector<std::string> out;
  for (const auto& p : f.passes) out.push_back(p.name);
  return out;
}

TEST_F(ObjectsGpuTest, ASceneWithoutObjectsSchedulesTodaysPasses) {
  render::Renderer plain(ctx(), default_scene(64, 36));
  // The default scene's frame before objects existed (capture: tonemap culled).
  EXPECT_EQ(pass_names(plain.capture(0.0)),
            (std::vector<std::string>{"water_waves", "water_waves_copy", "water_grid", "water_surface", "background",
                                      "capture"}));
  // The surface images first: every view of the frame (the dynamic cube maps' faces too) draws the same.
  // The first frame with objects also filters the environment for them, once.
  const std::vector<std::string> prefilter{"env_prefilter_mip0", "env_prefilter_mip1", "env_prefilter_mip2",
                                           "env_prefilter_mip3", "env_prefilter_mip4"};
  auto first = [&](std::vector<std::string> later) {
    later.insert(later.begin(), prefilter.begin(), prefilter.end());
    return later;
  };
  const std::vector<std::string> with_water{"water_waves", "water_waves_copy", "objects_opaque", "water_grid",
                                            "water_reflection", "water_surface", "background", "capture"};
  render::Renderer with(ctx(), default_scene(64, 36, {"objects.0.position=[0,1,0]"}));
  EXPECT_EQ(pass_names(with.capture(0.0)), first(with_water));
  EXPECT_EQ(pass_names(with.capture(0.0)), with_water);
  const std::vector<std::string> dry_passes{"objects_opaque", "background", "capture"};
  render::Renderer dry(ctx(), default_scene(64, 36, {"objects.0.position=[0,1,0]", "water.model=none"}));
  EXPECT_EQ(pass_names(dry.capture(0.0)), first(dry_passes));
  EXPECT_EQ(pass_names(dry.capture(0.0)), dry_passes);
}

} // namespace
} // namespace snell::test
