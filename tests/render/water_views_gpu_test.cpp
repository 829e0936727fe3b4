// The water's views of the objects (engine/render/water_views.cpp) and the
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
// - the reflection is what the mirrored camera sees: on flat water, the
//   local reflection recovered from the composite equals, pixel for pixel,
//   the frame rendered without water from the camera's mirror image (turned
//   upside down), for a checkered sphere whose near and far sides differ (a
//   mirrored view that culled the wrong faces would show its far side).
// - a blended pane shows in the reflection as the mirrored camera sees it;
// - an object wholly under the water never shows in the reflection: the
//   frame is the frame without it (the oblique near plane clips it).
// - the refraction: with a sphere under the water, a water pixel over it
//   differs from the frame without it by (1 - F) T (R - body), with
//   T = exp(-absorption d) per channel, d the distance along the pixel's ray
//   from the water to the sphere plus the sphere point's depth (the sky's
//   light comes down that far), R the sphere's radiance there (as above),
//   and the water body's light from the frame without the sphere. Same
//   tolerance.
// - an object above the water never shows in the refraction, however far the
//   ripple moves the lookup.
// - each pass is scheduled only when an object is on its side of the water
//   and the scene switches it on.
#include "engine/optics/fresnel.hpp"
#include "engine/objects/material_params.hpp"
#include "engine/render/renderer.hpp"
#include "tests/render/constant_env.hpp"
#include "tests/render/ggx_reference.hpp"
#include "tests/render/ray_sphere.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <fmt/format.h>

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

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Calls at(x, y, hit) for each pixel whose 3x3 neighbourhood all hit
// (`hit(x, y)`: an optional, the pixel's water and object distances along
// its ray), so no filtered outline is measured; returns how many.
template <class Hit, class At>
int for_each_inner_pixel(const Hit& hit, const At& at) {
  int n = 0;
  for (int y = 1; y + 1 < kH; ++y)
    for (int x = 1; x + 1 < kW; ++x) {
      const auto h = hit(x, y);
      if (!h) continue;
      bool edge = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) edge |= !hit(x + dx, y + dy);
      if (edge) continue;
      at(x, y, *h);
      ++n;
    }
  return n;
}

class WaterViewsGpuTest : public VulkanTest {};

TEST_F(WaterViewsGpuTest, TheCompositeIsTheSeedsFormula) {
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

TEST_F(WaterViewsGpuTest, TheReflectionIsWhatTheMirroredCameraSees) {
  ConstantEnv env("water_reflection_mirror", kL);
  const glm::dvec3 eye(0, 1.0, -6), target(0, 0.2, 0), up(0, 1, 0), centre(0, 1.2, 0);
  const std::vector<std::string> common = {"environment.type=exr", "environment.path=" + env.path(),
                                           "camera.fov_y_deg=40"};
  std::vector<std::string> water = common, sphere;
  for (const char* o : {"water.waves=[]", "water.reflection.resolution=1", "camera.position=[0,1.0,-6]",
                        "camera.target=[0,0.2,0]"})
    water.push_back(o);
  for (const char* o : {"objects.0.position=[0,1.2,0]", "objects.0.radius=0.8", "objects.0.rotation_deg=[30,40,0]",
                        "objects.0.material.texture=checker", "objects.0.material.texture_scale=6"})
    sphere.push_back(o);
  const auto bare = render::Renderer(ctx(), default_scene(kW, kH, water)).capture(0.0).radiance;
  const auto reflected = render::Renderer(ctx(), default_scene(kW, kH, joined(water, sphere))).capture(0.0).radiance;
  // The camera's mirror image in y = 0, looking at the target's, no water.
  const auto mirror_cam = joined(common, {"water.model=none", "camera.position=[0,-1.0,-6]", "camera.target=[0,-0.2,0]"});
  const auto direct = render::Renderer(ctx(), default_scene(kW, kH, joined(mirror_cam, sphere))).capture(0.0).radiance;
  const double f0_water = std::pow((1.0 - 1.333) / (1.0 + 1.333), 2.0);
  auto covered = [&](int x, int y) {  // the sphere behind the water along the mirrored ray
    const glm::dvec3 d = pixel_ray(eye, target, up, 40, kW, kH, x, y);
    if (d.y >= 0 || hit_sphere(eye, d, centre, 0.8)) return false;
    const glm::dvec3 at = eye + d * (-eye.y / d.y);
    return hit_sphere(at, {d.x, -d.y, d.z}, centre, 0.8).has_value();
  };
  int tested = 0, differing = 0;
  double worst = 0;
  for (int y = 1; y + 1 < kH; ++y)
    for (int x = 1; x + 1 < kW; ++x) {
      bool inside = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) inside &= covered(x + dx, y + dy);
      if (!inside) continue;
      const double f = optics::fresnel_schlick(-pixel_ray(eye, target, up, 40, kW, kH, x, y).y, f0_water);
      for (int c = 0; c < 3; ++c) {
        const double local = kL[c] + (reflected.at(x, y, c) - bare.at(x, y, c)) / f;
        const double want = direct.at(x, kH - 1 - y, c);
        const double e = std::abs(local - want) / kL[c];
        worst = std::max(worst, e);
        differing += e > 0.02;
      }
      ++tested;
    }
  EXPECT_GT(tested, 100);
  // Checker squares may differ along their edges by a texel of rounding: 2% of the channels.
  EXPECT_LE(differing, tested * 3 / 50) << "worst " << worst;
  std::printf("  %d pixels, %d channels over 2%% of L, worst %.2e\n", tested, differing, worst);
}

TEST_F(WaterViewsGpuTest, TheReflectionShowsTheBlendedObjectsAsTheMirroredCameraSeesThem) {
  // As above, with a half-transparent pane facing the camera instead of the
  // sphere: the local reflection recovered from the composite is the pane
  // over the environment, as the mirrored camera sees it without water.
  ConstantEnv env("water_reflection_pane", kL);
  const glm::dvec3 eye(0, 1.0, -6), target(0, 0.2, 0), up(0, 1, 0);
  const std::vector<std::string> common = {"environment.type=exr", "environment.path=" + env.path(),
                                           "camera.fov_y_deg=40"};
  std::vector<std::string> water = common;
  for (const char* o : {"water.waves=[]", "water.reflection.resolution=1", "camera.position=[0,1.0,-6]",
                        "camera.target=[0,0.2,0]"})
    water.push_back(o);
  const std::vector<std::string> pane = {"objects.0.shape=plane", "objects.0.size=[1.6, 1.2]",
                                         "objects.0.position=[0, 1.2, 0]", "objects.0.rotation_deg=[-90, 0, 0]",
                                         "objects.0.material.type=transparent", "objects.0.material.alpha=0.5",
                                         "objects.0.material.base_color=[0.9, 0.3, 0.2]",
                                         "objects.0.material.alpha_mode=blend"};
  const auto bare = render::Renderer(ctx(), default_scene(kW, kH, water)).capture(0.0).radiance;
  render::Renderer with(ctx(), default_scene(kW, kH, joined(water, pane)));
  const auto frame = with.capture(0.0);
  const auto names = passes_of(frame);
  ASSERT_NE(std::find(names.begin(), names.end(), "water_reflection/objects_blend"), names.end());
  const auto& reflected = frame.radiance;
  const auto mirror_cam = joined(common, {"water.model=none", "camera.position=[0,-1.0,-6]", "camera.target=[0,-0.2,0]"});
  const auto direct = render::Renderer(ctx(), default_scene(kW, kH, joined(mirror_cam, pane))).capture(0.0).radiance;
  const double f0_water = std::pow((1.0 - 1.333) / (1.0 + 1.333), 2.0);
  auto through_pane = [&](int x, int y, double margin) {  // the mirrored ray meets the pane (z = 0) inside it
    const glm::dvec3 d = pixel_ray(eye, target, up, 40, kW, kH, x, y);
    if (d.y >= 0 || d.z <= 0) return false;
    const glm::dvec3 at = eye + d * (-eye.y / d.y);
    if (at.z >= 0) return false;  // the water in front of the pane's foot
    const glm::dvec3 m(d.x, -d.y, d.z);
    const glm::dvec3 p = at + m * (-at.z / m.z);
    return std::abs(p.x) < 0.8 - margin && std::abs(p.y - 1.2) < 0.6 - margin;
  };
  int tested = 0, differing = 0;
  double worst = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      if (!through_pane(x, y, 0.08)) continue;
      const double f = optics::fresnel_schlick(-pixel_ray(eye, target, up, 40, kW, kH, x, y).y, f0_water);
      for (int c = 0; c < 3; ++c) {
        const double local = kL[c] + (reflected.at(x, y, c) - bare.at(x, y, c)) / f;
        const double e = std::abs(local - direct.at(x, kH - 1 - y, c)) / kL[c];
        worst = std::max(worst, e);
        differing += e > 0.02;
      }
      ++tested;
    }
  EXPECT_GT(tested, 50);
  EXPECT_EQ(differing, 0) << "worst " << worst;
  // And the pane is there: the local reflection is not the environment.
  double moved = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (through_pane(x, y, 0.08)) moved = std::max(moved, double(std::abs(reflected.at(x, y, 0) - bare.at(x, y, 0))));
  EXPECT_GT(moved, 1e-3);
  std::printf("  %d pixels through the pane, worst %.2e of L\n", tested, worst);
}

TEST_F(WaterViewsGpuTest, AnObjectUnderTheWaterNeverShowsInTheReflection) {
  ConstantEnv env("water_reflection_under", kL);
  // The refraction off, and a sphere above the water behind the camera, so
  // that the reflection is drawn, with the submerged sphere in its draws.
  const std::vector<std::string> base = {"environment.type=exr", "environment.path=" + env.path(), "water.waves=[]",
                                         "camera.position=[0,2.0,-6]", "camera.target=[0,0,2]",
                                         "camera.fov_y_deg=50", "water.refraction.enabled=false",
                                         "objects.0.position=[0,1,-30]"};
  const auto without = render::Renderer(ctx(), default_scene(kW, kH, base)).capture(0.0).radiance;
  // Wholly under the water, in front of the camera: its mirror image would
  // float at y in [0.3, 2.3], over the water the camera sees.
  render::Renderer r(ctx(), default_scene(kW, kH, joined(base, {"objects.1.position=[0,-1.3,1]", "objects.1.radius=1",
                                                                "objects.1.material.base_color=[0.9,0.1,0.1]"})));
  const auto frame = r.capture(0.0);
  const auto names = passes_of(frame);
  ASSERT_NE(std::find(names.begin(), names.end(), "water_reflection"), names.end());
  double worst = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(frame.radiance.at(x, y, c) - without.at(x, y, c))));
  EXPECT_LT(worst, 1e-6) << "the submerged sphere changed a pixel by " << worst;
}

TEST_F(WaterViewsGpuTest, TheRefractionIsAbsorbedOnItsWayThroughTheWater) {
  ConstantEnv env("water_refraction", kL);
  const glm::dvec3 eye(0, 1.5, -5), target(0, -0.5, 0), up(0, 1, 0), centre(0, -1.2, 0);
  const double fov = 40, radius = 1.0;
  const glm::dvec3 absorption(0.5, 0.2, 0.05);
  const std::vector<std::string> base = {"environment.type=exr", "environment.path=" + env.path(), "water.waves=[]",
                                         "water.refraction.resolution=1", "water.absorption=[0.5,0.2,0.05]",
                                         "camera.position=[0,1.5,-5]", "camera.target=[0,-0.5,0]",
                                         "camera.fov_y_deg=40"};
  const auto without = render::Renderer(ctx(), default_scene(kW, kH, base)).capture(0.0).radiance;
  auto set = base;
  for (const char* o : {"objects.0.position=[0,-1.2,0]", "objects.0.radius=1",
                        "objects.0.material.base_color=[0.8,0.7,0.6]", "objects.0.material.roughness=1"})
    set.push_back(o);
  const scene::Scene s = default_scene(kW, kH, set);
  render::Renderer r(ctx(), s);
  const auto frame = r.capture(0.0);
  const auto names = passes_of(frame);
  ASSERT_NE(std::find(names.begin(), names.end(), "water_refraction"), names.end());
  ASSERT_EQ(std::find(names.begin(), names.end(), "water_reflection"), names.end());  // nothing above the water
  const gpu::ObjectGpu o = objects::object_gpu(s.objects[0]);
  const double f0_water = std::pow((1.0 - 1.333) / (1.0 + 1.333), 2.0);
  // The water along the pixel's ray, and the sphere behind it.
  auto below = [&](int x, int y) -> std::optional<std::pair<double, double>> {
    const glm::dvec3 d = pixel_ray(eye, target, up, fov, kW, kH, x, y);
    if (d.y >= 0) return std::nullopt;
    const double tw = -eye.y / d.y;
    const auto ts = hit_sphere(eye, d, centre, radius);
    if (!ts || *ts <= tw) return std::nullopt;
    return std::pair(tw, *ts);
  };
  double worst = 0;
  const int tested = for_each_inner_pixel(below, [&](int x, int y, const std::pair<double, double>& h) {
    const glm::dvec3 d = pixel_ray(eye, target, up, fov, kW, kH, x, y);
    const double f = optics::fresnel_schlick(-d.y, f0_water);
    const glm::dvec3 p = eye + d * h.second, n = glm::normalize(p - centre);
    const double nv = glm::dot(n, -d);
    const glm::dvec2 ab = ggx_lobe_albedo(nv, o.f0.w, 600, 300);
    for (int c = 0; c < 3; ++c) {
      const double rad = kL[c] * (o.f0[c] * ab.x + ab.y + s.objects[0].material.base_color[c] *
                                                            (1.0 - optics::fresnel_schlick(nv, o.f0[c])));
      const double body = (without.at(x, y, c) - f * kL[c]) / (1.0 - f);
      const double t = std::exp(-absorption[c] * (h.second - h.first - p.y));  // p.y < 0: its depth
      const double want = (1.0 - f) * t * (rad - body);
      const double got = frame.radiance.at(x, y, c) - without.at(x, y, c);
      const double e = std::abs(got - want) / kL[c];
      worst = std::max(worst, e);
      EXPECT_LT(e, 0.015) << "pixel " << x << "," << y << " d " << h.second - h.first << " channel " << c
                          << ": " << got << " vs " << want;
    }
  });
  EXPECT_GT(tested, 150);
  std::printf("  %d pixels over the sphere, worst error %.2e of L\n", tested, worst);
}

// A half-transparent horizontal pane under flat water, the water body
// behind it: each water pixel over it minus the same pixel without it equals
// (1 - F) a T (R - body), with a the pane's alpha, R its radiance where the
// pixel's ray meets it (the split-sum quadrature, as above) and T from the
// water along the ray plus the pane's depth, all in double from the pixel's
// ray. The pane draws after the objects' refraction (blended, back to front).
TEST_F(WaterViewsGpuTest, TheRefractionShowsTheBlendedObjectsAbsorbedOnTheirWayUp) {
  ConstantEnv env("water_refraction_pane", kL);
  const glm::dvec3 eye(0, 1.5, -5), target(0, -0.5, 0), up(0, 1, 0);
  const double fov = 40, pane_y = -0.8, alpha = 0.5;
  const glm::dvec3 absorption(0.5, 0.2, 0.05), base(0.8, 0.7, 0.6);
  const std::vector<std::string> common = {"environment.type=exr", "environment.path=" + env.path(), "water.waves=[]",
                                           "water.refraction.resolution=1", "water.absorption=[0.5,0.2,0.05]",
                                           "camera.position=[0,1.5,-5]", "camera.target=[0,-0.5,0]",
                                           "camera.fov_y_deg=40"};
  const auto without = render::Renderer(ctx(), default_scene(kW, kH, common)).capture(0.0).radiance;
  const scene::Scene s = default_scene(
      kW, kH, joined(common, {"objects.0.shape=plane", "objects.0.size=[3, 3]", "objects.0.position=[0, -0.8, 0]",
                              "objects.0.material.type=transparent", "objects.0.material.alpha=0.5",
                              "objects.0.material.alpha_mode=blend", "objects.0.material.base_color=[0.8,0.7,0.6]",
                              "objects.0.material.roughness=1"}));
  render::Renderer r(ctx(), s);
  const auto frame = r.capture(0.0);
  const auto names = passes_of(frame);
  ASSERT_NE(std::find(names.begin(), names.end(), "water_refraction/objects_blend"), names.end());
  ASSERT_EQ(std::find(names.begin(), names.end(), "water_reflection"), names.end());  // nothing above the water
  const gpu::ObjectGpu o = objects::object_gpu(s.objects[0]);
  const double f0_water = std::pow((1.0 - 1.333) / (1.0 + 1.333), 2.0);
  // The water along the pixel's ray and the pane (|x|, |z| < 1.5 at y = pane_y) behind it.
  auto below = [&](int x, int y) -> std::optional<std::pair<double, double>> {
    const glm::dvec3 d = pixel_ray(eye, target, up, fov, kW, kH, x, y);
    if (d.y >= 0) return std::nullopt;
    const double tw = -eye.y / d.y, tp = (pane_y - eye.y) / d.y;
    const glm::dvec3 p = eye + d * tp;
    if (std::abs(p.x) >= 1.5 || std::abs(p.z) >= 1.5) return std::nullopt;
    return std::pair(tw, tp);
  };
  double worst = 0;
  const int tested = for_each_inner_pixel(below, [&](int x, int y, const std::pair<double, double>& h) {
    const glm::dvec3 d = pixel_ray(eye, target, up, fov, kW, kH, x, y);
    const double f = optics::fresnel_schlick(-d.y, f0_water);
    const double nv = -d.y;  // the pane faces +Y
    const glm::dvec2 ab = ggx_lobe_albedo(nv, o.f0.w, 600, 300);
    for (int c = 0; c < 3; ++c) {
      const double rad = kL[c] * (o.f0[c] * ab.x + ab.y + base[c] * (1.0 - optics::fresnel_schlick(nv, o.f0[c])));
      const double body = (without.at(x, y, c) - f * kL[c]) / (1.0 - f);
      const double t = std::exp(-absorption[c] * (h.second - h.first - pane_y));
      const double want = (1.0 - f) * alpha * t * (rad - body);
      const double got = frame.radiance.at(x, y, c) - without.at(x, y, c);
      const double e = std::abs(got - want) / kL[c];
      worst = std::max(worst, e);
      // 1.5e-3 of L: measured 5.3e-4; leaving out the water body's light
      // between the surface and the pane (a (1 - T) body) gives 2.9e-3.
      EXPECT_LT(e, 1.5e-3) << "pixel " << x << "," << y << " channel " << c << ": " << got << " vs " << want;
    }
  });
  EXPECT_GT(tested, 150);
  std::printf("  %d pixels over the pane, worst error %.2e of L\n", tested, worst);
}

TEST_F(WaterViewsGpuTest, AnObjectAboveTheWaterNeverShowsInTheRefraction) {
  ConstantEnv env("water_refraction_above", kL);
  // Waves and the largest ripple move the lookup by many pixels; a sphere
  // under the water behind the camera makes the refraction drawn.
  const glm::dvec3 eye(0, 2.0, -6), target(0, 0.5, 0), up(0, 1, 0), centre(0, 1.2, 0);
  const std::vector<std::string> base = {"environment.type=exr", "environment.path=" + env.path(),
                                         "water.reflection.enabled=false", "water.refraction.ripple=1",
                                         "camera.position=[0,2.0,-6]", "camera.target=[0,0.5,0]",
                                         "camera.fov_y_deg=40", "objects.0.position=[0,-3,-30]"};
  const auto without = render::Renderer(ctx(), default_scene(kW, kH, base)).capture(0.0).radiance;
  render::Renderer r(ctx(), default_scene(kW, kH, joined(base, {"objects.1.position=[0,1.2,0]", "objects.1.radius=0.8",
                                                                "objects.1.material.base_color=[0.9,0.1,0.1]"})));
  const auto frame = r.capture(0.0);
  const auto names = passes_of(frame);
  ASSERT_NE(std::find(names.begin(), names.end(), "water_refraction"), names.end());
  int compared = 0;
  double worst = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      bool near_sphere = false;  // the sphere itself, and a pixel around it, differ
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          near_sphere |= hit_sphere(eye, pixel_ray(eye, target, up, 40, kW, kH, x + dx, y + dy), centre, 0.8).has_value();
      if (near_sphere) continue;
      for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(frame.radiance.at(x, y, c) - without.at(x, y, c))));
      ++compared;
    }
  EXPECT_GT(compared, 3000);
  EXPECT_LT(worst, 1e-6) << "the sphere above the water changed a water pixel by " << worst;
}

TEST_F(WaterViewsGpuTest, EachViewIsScheduledOnlyWhenAnObjectIsOnItsSide) {
  auto scheduled = [&](const std::vector<std::string>& set) {
    render::Renderer r(ctx(), default_scene(48, 27, set));
    const auto names = passes_of(r.capture(0.0));
    auto has = [&](const char* n) { return std::find(names.begin(), names.end(), n) != names.end(); };
    return std::pair(has("water_reflection"), has("water_refraction"));
  };
  using P = std::pair<bool, bool>;
  EXPECT_EQ(scheduled({}), P(false, false));
  EXPECT_EQ(scheduled({"objects.0.position=[0,1,10]"}), P(true, false));    // above the water
  EXPECT_EQ(scheduled({"objects.0.position=[0,-1,10]"}), P(false, true));   // below it
  EXPECT_EQ(scheduled({"objects.0.position=[0,0,10]"}), P(true, true));     // through it
  EXPECT_EQ(scheduled({"objects.0.position=[0,0,10]", "water.reflection.enabled=false"}), P(false, true));
  EXPECT_EQ(scheduled({"objects.0.position=[0,0,10]", "water.refraction.enabled=false"}), P(true, false));
  EXPECT_EQ(scheduled({"objects.0.position=[0,0,10]", "water.model=none"}), P(false, false));
  // Nothing when the camera looks away from the water (no grid, no surface, no views).
  EXPECT_EQ(scheduled({"objects.0.position=[0,0,10]", "camera.target=[0,50,1]"}), P(false, false));
  // The blended objects' pass in a view only when one of them reaches into it:
  // a pane above the water is in the reflection, not the refraction, and below it the other way.
  auto blended_in = [&](const char* y) {
    render::Renderer r(ctx(), default_scene(48, 27, {"objects.0.position=[0,0,10]", "objects.1.shape=plane",
                                                     "objects.1.size=[1, 1]", fmt::format("objects.1.position=[1,{},10]", y),
                                                     "objects.1.material.type=transparent", "objects.1.material.alpha=0.5",
                                                     "objects.1.material.alpha_mode=blend"}));
    const auto names = passes_of(r.capture(0.0));
    auto has = [&](const char* n) { return std::find(names.begin(), names.end(), n) != names.end(); };
    return std::pair(has("water_reflection/objects_blend"), has("water_refraction/objects_blend"));
  };
  EXPECT_EQ(blended_in("1"), P(true, false));
  EXPECT_EQ(blended_in("-1"), P(false, true));
}

} // namespace
} // namespace snell::test
