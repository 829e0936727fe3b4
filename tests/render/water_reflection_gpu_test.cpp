// The water's planar reflection (engine/render/water_reflection.cpp) and the
// seed's composite against references written here, on flat water
// (water.waves = []) in a constant environment L with no sun:
// - the composite: with a dark opaque sphere over the water, a water pixel
//   whose mirrored ray meets the sphere differs from the same scene without
//   objects by F (R - L): F Schlick's for water (F0 = ((1 - 1.333) / 2.333)^2)
//   at the pixel's angle, R the sphere's radiance where the mirrored ray hits
//   it (the split sum in a constant environment, as objects_gpu_test: A and B
//   by the quadrature of ggx_reference.hpp), both in double on the CPU from
//   the pixel's ray. Tolerance 1.5% of F L (the BRDF table's bilinear lookup,
//   half-float prefiltering); pixels at the sphere's outline are left out.
// - an object wholly under the water never shows in the reflection: the
//   frame is the frame without it (the oblique near plane clips it).
// - the pass is scheduled only for a scene with water, objects and
//   water.reflection.enabled.
#include "engine/optics/fresnel.hpp"
#include "engine/objects/material_params.hpp"
#include "engine/render/renderer.hpp"
#include "tests/render/constant_env.hpp"
#include "tests/render/ggx_reference.hpp"
#include "tests/render/ray_sphere.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace snell::test {
namespace {

constexpr int kW = 64, kH = 64;
const glm::dvec3 kL(0.6, 0.8, 1.0);

std::vector<std::string> passes_of(const render::FrameCapture& f) {
  std::vector<std::string> out;
  for (const auto& p : f.passes) out.push_back(p.name);
  return out;
}

class WaterReflectionGpuTest : public VulkanTest {};

TEST_F(WaterReflectionGpuTest, TheCompositeIsTheSeedsFormula) {
  ConstantEnv env("water_reflection", kL);
  const glm::dvec3 eye(0, 1.0, -6), target(0, 0.2, 0), up(0, 1, 0), centre(0, 1.2, 0);
  const double fov = 40, radius = 0.8;
  std::vector<std::string> base = {"environment.type=exr", "environment.path=" + env.path(), "water.waves=[]",
                                   "water.reflection.resolution=1", "camera.position=[0,1.0,-6]",
                                   "camera.target=[0,0.2,0]", "camera.fov_y_deg=40"};
  const auto without = render::Renderer(ctx(), default_scene(kW, kH, base)).capture(0.0).radiance;
  auto set = base;
  for (const char* o : {"objects.0.position=[0,1.2,0]", "objects.0.radius=0.8",
                        "objects.0.material.base_color=[0.1,0.1,0.1]", "objects.0.material.roughness=1"})
    set.push_back(o);
  const scene::Scene s = default_scene(kW, kH, set);
  render::Renderer r(ctx(), s);
  const auto frame = r.capture(0.0);
  const auto& with = frame.radiance;
  const gpu::ObjectGpu o = objects::object_gpu(s.objects[0]);
  const double f0_water = std::pow((1.0 - 1.333) / (1.0 + 1.333), 2.0);

  // Where the pixel's ray meets the water, and the mirrored ray the sphere.
  struct Hit { bool water = false; std::optional<double> t_sphere; glm::dvec3 mirrored, at; };
  auto trace = [&](int x, int y) {
    Hit h;
    const glm::dvec3 d = pixel_ray(eye, target, up, fov, kW, kH, x, y);
    if (d.y >= 0 || hit_sphere(eye, d, centre, radius)) return h;  // sky, or the sphere seen directly
    h.water = true;
    h.at = eye + d * (-eye.y / d.y);
    h.mirrored = {d.x, -d.y, d.z};
    h.t_sphere = hit_sphere(h.at, h.mirrored, centre, radius);
    return h;
  };
  int covered = 0, open = 0;
  double worst = 0;
  for (int y = 1; y + 1 < kH; ++y)
    for (int x = 1; x + 1 < kW; ++x) {
      const Hit h = trace(x, y);
      if (!h.water) continue;
      bool edge = false;  // a neighbour of another kind: rasterised coverage may differ there
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Hit n = trace(x + dx, y + dy);
          edge |= n.water != h.water || n.t_sphere.has_value() != h.t_sphere.has_value();
        }
      if (edge) continue;
      const glm::dvec3 d = pixel_ray(eye, target, up, fov, kW, kH, x, y);
      const double f = optics::fresnel_schlick(-d.y, f0_water);  // n = +Y, cos = v.n
      glm::dvec3 local = kL;  // uncovered: env (+ no sun), so the frames agree
      if (h.t_sphere) {
        const glm::dvec3 p = h.at + h.mirrored * *h.t_sphere;
        const glm::dvec3 n = glm::normalize(p - centre);
        const double nv = glm::dot(n, -h.mirrored);
        const glm::dvec2 ab = ggx_lobe_albedo(nv, o.f0.w, 600, 300);
        for (int c = 0; c < 3; ++c)
          local[c] = kL[c] * (o.f0[c] * ab.x + ab.y + s.objects[0].material.base_color[c] *
                                                          (1.0 - optics::fresnel_schlick(nv, o.f0[c])));
        ++covered;
      } else {
        ++open;
      }
      for (int c = 0; c < 3; ++c) {
        const double want = f * (local[c] - kL[c]);
        const double got = with.at(x, y, c) - without.at(x, y, c);
        const double e = std::abs(got - want) / (f * kL[c]);
        worst = std::max(worst, e);
        EXPECT_LT(e, 0.015) << "pixel " << x << "," << y << " F " << f << " channel " << c << ": " << got << " vs "
                            << want;
      }
    }
  EXPECT_GT(covered, 40);
  EXPECT_GT(open, 200);
  std::printf("  %d covered and %d open water pixels, worst error %.2e of F L\n", covered, open, worst);
}

TEST_F(WaterReflectionGpuTest, AnObjectUnderTheWaterNeverShowsInTheReflection) {
  ConstantEnv env("water_reflection_under", kL);
  const std::vector<std::string> base = {"environment.type=exr", "environment.path=" + env.path(), "water.waves=[]",
                                         "camera.position=[0,2.0,-6]", "camera.target=[0,0,2]",
                                         "camera.fov_y_deg=50"};
  const auto without = render::Renderer(ctx(), default_scene(kW, kH, base)).capture(0.0).radiance;
  auto set = base;
  // Wholly under the water, in front of the camera: its mirror image would
  // float at y in [0.3, 2.3], over the water the camera sees.
  for (const char* o : {"objects.0.position=[0,-1.3,1]", "objects.0.radius=1",
                        "objects.0.material.base_color=[0.9,0.1,0.1]"})
    set.push_back(o);
  render::Renderer r(ctx(), default_scene(kW, kH, set));
  const auto frame = r.capture(0.0);
  const auto names = passes_of(frame);
  ASSERT_NE(std::find(names.begin(), names.end(), "water_reflection"), names.end());
  double worst = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(frame.radiance.at(x, y, c) - without.at(x, y, c))));
  EXPECT_LT(worst, 1e-6) << "the submerged sphere changed a pixel by " << worst;
}

TEST_F(WaterReflectionGpuTest, ScheduledOnlyWithWaterObjectsAndTheSwitchOn) {
  auto has = [&](const std::vector<std::string>& set) {
    render::Renderer r(ctx(), default_scene(48, 27, set));
    const auto names = passes_of(r.capture(0.0));
    return std::find(names.begin(), names.end(), "water_reflection") != names.end();
  };
  EXPECT_FALSE(has({}));
  EXPECT_TRUE(has({"objects.0.position=[0,1,0]"}));
  EXPECT_FALSE(has({"objects.0.position=[0,1,0]", "water.reflection.enabled=false"}));
  EXPECT_FALSE(has({"objects.0.position=[0,1,0]", "water.model=none"}));
  // Nothing when the camera looks away from the water (no grid, no surface, no reflection).
  EXPECT_FALSE(has({"objects.0.position=[0,1,0]", "camera.target=[0,50,1]"}));
}

} // namespace
} // namespace snell::test
