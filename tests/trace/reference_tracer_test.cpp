// The reference ray tracer (engine/trace) against closed forms written here:
// - a ray through the centre of a glass sphere leaves it undeviated;
// - a tilted ray through a glass slab of thickness d leaves parallel to
//   itself, shifted sideways by d sin(theta - theta_t) / cos(theta_t)
//   (Hecht, Optics, 4th ed., problem 4.x; theta_t by Snell's law);
// - energy is conserved at every interface: a glass sphere that absorbs
//   nothing, in a constant environment L, shows L along every ray (what
//   reflects plus what refracts is all there was);
// - a sphere of index 1.0 is invisible: the image equals the environment's;
// - dispersion: blue (the larger index) is bent more than red;
// - the image does not depend on the number of threads;
// - the image converges as the samples per pixel double;
// - what it cannot trace is refused, naming the field.
#include "engine/core/error.hpp"
#include "engine/trace/reference_tracer.hpp"
#include "tests/render/constant_env.hpp"

#include <cmath>
#include <fmt/format.h>
#include <filesystem>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace snell::trace {
namespace {

constexpr double kPi = std::numbers::pi;

scene::Scene glass_scene(const std::vector<std::string>& extra, const std::string& env_path = "") {
  std::vector<std::string> set = {"water.model=none", "render.width=48", "render.height=32",
                                  "techniques.refraction=reference", "techniques.reference.samples=1",
                                  "objects.0.material.type=glass", "objects.0.material.thickness=2",
                                  "objects.0.radius=1", "objects.0.position=[0,0,0]", "camera.position=[0,0,-5]",
                                  "camera.target=[0,0,0]", "camera.fov_y_deg=30"};
  if (!env_path.empty()) set.insert(set.end(), {"environment.type=exr", "environment.path=" + env_path});
  set.insert(set.end(), extra.begin(), extra.end());
  return scene::load_scene(SNELL_SOURCE_DIR "/scenes/default.json", set);
}

TEST(ReferenceTracer, ARayThroughTheCentreIsUndeviated) {
  const TraceScene scene(glass_scene({}));
  const glm::dvec3 d = glm::normalize(glm::dvec3(0.3, -0.2, 1.0));
  const auto path = refracted_path(scene, {-4.0 * d, d}, 4);
  ASSERT_EQ(path.size(), 3u);  // in, through, out
  for (const Ray& r : path) EXPECT_NEAR(glm::length(r.dir - d), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(path.back().origin - d), 0.0, 1e-6);  // leaves on the far side of the centre
}

TEST(ReferenceTracer, ASlabShiftsARaySidewaysByTheClosedForm) {
  const double thickness = 0.3, n = 1.5;
  const TraceScene scene(glass_scene({"objects.0.shape=box", "objects.0.size=[10,10,0.3]"}));
  for (double deg : {10.0, 35.0, 60.0, 80.0}) {
    const double th = deg * kPi / 180, tt = std::asin(std::sin(th) / n);
    const glm::dvec3 d(std::sin(th), 0.0, std::cos(th));
    const glm::dvec3 o(0.1, 0.2, -0.5);
    const auto path = refracted_path(scene, {o, d}, 4);
    ASSERT_EQ(path.size(), 3u) << deg;
    const Ray& out = path.back();
    EXPECT_NEAR(glm::length(out.dir - d), 0.0, 1e-12) << deg;  // parallel to the incident ray
    // Distance between the incident line and the outgoing one.
    const glm::dvec3 w = out.origin - o;
    const double shift = glm::length(w - glm::dot(w, d) * d);
    EXPECT_NEAR(shift, thickness * std::sin(th - tt) / std::cos(tt), 1e-6) << deg;
  }
}

TEST(ReferenceTracer, EnergyIsConservedAtEveryInterface) {
  const glm::dvec3 l(0.6, 0.8, 1.0);
  const test::ConstantEnv env("trace_energy", l);
  const TraceScene scene(glass_scene({}, env.path()));
  // Rays at every offset from the centre up to 0.95 of the radius. Nearer
  // grazing, light trapped inside reflects past kMaxDepth interfaces, and the
  // tracer drops it (1e-3 of L at 0.999 of the radius).
  double worst = 0;
  for (int i = 0; i < 200; ++i) {
    const double b = 0.95 * std::sqrt((i + 0.5) / 200.0), a = i * 2.399963;
    const glm::dvec3 o(b * std::cos(a), b * std::sin(a), -3.0);
    const glm::dvec3 got = trace_ray(scene, {o, {0, 0, 1}});
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(got[c] - l[c]) / l[c]);
  }
  EXPECT_LT(worst, 1e-4) << "light lost or made at an interface";
  // Absorbing glass loses light, never gains it.
  const TraceScene tinted(glass_scene({"objects.0.material.attenuation_color=[0.5,0.9,1]",
                                       "objects.0.material.attenuation_distance=1"}, env.path()));
  const glm::dvec3 got = trace_ray(tinted, {{0.1, 0.1, -3}, {0, 0, 1}});
  EXPECT_LT(got.r, 0.6 * l.r);
  EXPECT_NEAR(got.b, l.b, 1e-4);
}

TEST(ReferenceTracer, ASphereOfIndexOneIsInvisible) {
  const auto shared = std::string(SNELL_SOURCE_DIR "/../shared/assets/openexr-images/env/KernerEnvLatLong.exr");
  const char* dir = std::getenv("SNELL_ASSETS_DIR");
  const std::string envmap = dir ? std::string(dir) + "/openexr-images/env/KernerEnvLatLong.exr" : shared;
  if (!std::filesystem::exists(envmap)) GTEST_SKIP() << "shared assets not found (set SNELL_ASSETS_DIR)";
  const auto with = render_reference(glass_scene({"objects.0.material.ior=1"}, envmap));
  const auto without = render_reference(glass_scene({"objects.0.position=[0,0,-50]", "objects.0.radius=0.01"}, envmap));
  double worst = 0;
  for (size_t k = 0; k < with.data.size(); ++k) worst = std::max(worst, double(std::abs(with.data[k] - without.data[k])));
  EXPECT_LT(worst, 1e-5);
}

TEST(ReferenceTracer, DispersionBendsBlueMoreThanRed) {
  const TraceScene scene(glass_scene({"objects.0.material.dispersion=3"}));
  const glm::dvec3 d(0, 0, 1);
  const Ray in{{0.6, 0.0, -3.0}, d};
  const glm::dvec3 red = refracted_path(scene, in, 2, 0).back().dir;
  const glm::dvec3 blue = refracted_path(scene, in, 2, 2).back().dir;
  EXPECT_GT(std::acos(glm::dot(blue, d)), std::acos(glm::dot(red, d)) + 1e-4);
}

TEST(ReferenceTracer, TheImageDoesNotDependOnThreads) {
  const auto s = glass_scene({"techniques.reference.samples=2"});
  const auto one = render_reference(s, 1), three = render_reference(s, 3);
  EXPECT_EQ(one.data, three.data);
}

// The refraction families' reference under refinement: each pixel is the
// mean of n x n stratified rays, so the image converges as n grows, the
// differences between successive levels (n = 1, 2, 4, 8) falling at least
// 1.5-fold per doubling (order 1 where a pixel straddles the sphere's
// outline, 2 inside it; measured 1.6 and 2.5: 0.022, 0.014, 0.0056), to
// under 1% at n = 8. The tracer is deterministic, so these are exact.
TEST(ReferenceTracer, SupersamplingConvergesAsTheSamplesDouble) {
  std::vector<image::FloatImage> levels;
  for (const int n : {1, 2, 4, 8}) levels.push_back(render_reference(glass_scene({fmt::format("techniques.reference.samples={}", n)})));
  // RMS over R, G, B of the radiance clipped to 1 (as the display clips it:
  // the sun's disk, thousands of times brighter, would otherwise be all of it).
  auto rms = [](const image::FloatImage& a, const image::FloatImage& b) {
    double se = 0;
    size_t n = 0;
    for (size_t k = 0; k < a.data.size(); ++k)
      if (k % 4 != 3) se += std::pow(std::min(double(a.data[k]), 1.0) - std::min(double(b.data[k]), 1.0), 2), ++n;
    return std::sqrt(se / double(n));
  };
  std::vector<double> d;
  for (size_t k = 0; k + 1 < levels.size(); ++k) d.push_back(rms(levels[k], levels[k + 1]));
  for (size_t k = 0; k + 1 < d.size(); ++k) {
    EXPECT_GT(d[k] / d[k + 1], 1.5) << "n = " << (1 << k) << " -> " << (2 << k) << " -> " << (4 << k) << ": " << d[k]
                                    << ", " << d[k + 1];
    EXPECT_LT(std::log2(d[k] / d[k + 1]), 2.5) << "faster than the box filter can converge";
  }
  EXPECT_LT(d.back(), 0.01);
  std::printf("supersampling: successive RMS differences %.3g, %.3g, %.3g\n", d[0], d[1], d[2]);
}

TEST(ReferenceTracer, RefusesWhatItCannotTraceNamingTheField) {
  auto message = [](const std::vector<std::string>& set) {
    try {
      TraceScene scene(glass_scene(set));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message({"water.model=sines"}).find("water.model"), std::string::npos);
  EXPECT_NE(message({"objects.0.material.type=opaque"}).find("objects.0"), std::string::npos);
  EXPECT_NE(message({"objects.0.material.thickness=0"}).find("thickness"), std::string::npos);
  EXPECT_NE(message({"objects.0.material.type=metal", "objects.0.material.roughness=0.3"}).find("roughness"),
            std::string::npos);
  EXPECT_EQ(message({"objects.0.material.type=mirror"}), "(accepted)");
}

} // namespace
} // namespace snell::trace
