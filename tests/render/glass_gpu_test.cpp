// Glass on the GPU (techniques.refraction single, shaders/object.frag)
// against the reference ray tracer (engine/trace, tests/trace check it
// against closed forms) and against itself:
// - single and double refraction against the reference on scenes/glass.json:
//   the sRGB RMSE over the image and over the glass's pixels is printed (the
//   README's figures) and bounded; double is nearer than single (the
//   objects issue's claim, Wyman 2005);
// - single refraction is the seed's lookup: in a smooth environment given as
//   a function, each pixel of a glass sphere is F env(r) + (1 - F) env(t),
//   F per techniques.fresnel (exact, Schlick, cg), t refracted once at the hit (one index per channel with
//   dispersion), computed here in double from the pixel's ray, to 1.5% (the
//   GPU looks the map up through its resampled cube);
// - a sphere of index 1.0 shows the environment behind it;
// - dispersion = 0 renders bit-identical to a dispersion too small to change
//   any index in single precision (the per-channel path), with and without
//   water behind the glass (which it then refracts in screen space);
// - no NaN or Inf at indices 1.0, 1.0001 and 4, at grazing incidence or with
//   the camera inside the glass, single or double, and double over water;
// - glass_back is scheduled only for double refraction of a scene with glass.
#include "engine/image/tonemap.hpp"
#include "engine/render/renderer.hpp"
#include "engine/trace/reference_tracer.hpp"
#include "engine/optics/fresnel.hpp"
#include "engine/optics/refraction.hpp"
#include "tests/render/constant_env.hpp"
#include "tests/render/ray_sphere.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/assets_required.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <cmath>

namespace snell::test {
namespace {

class GlassGpuTest : public VulkanTest {
protected:
  void SetUp() override {
    VulkanTest::SetUp();
    if (assets_dir_or_empty().empty()) SNELL_ASSETS_MISSING("shared assets not found (set SNELL_ASSETS_DIR)");
  }
  scene::Scene glass(std::vector<std::string> set, int w = 96, int h = 54) {
    set.push_back("render.width=" + std::to_string(w));
    set.push_back("render.height=" + std::to_string(h));
    return scene::load_scene(SNELL_SOURCE_DIR "/scenes/glass.json", set);
  }
  image::FloatImage gpu(const scene::Scene& s) { return render::Renderer(ctx(), s).capture(0.0).radiance; }
};

struct Errors {
  double rmse = 0, on_glass = 0;
};

// RMSE of the tone-mapped sRGB images (0..1, what is seen; linear HDR error
// is all in the brightest sky) over all pixels and over the pixels the
// objects change (against `bare`).
Errors rmse(const image::FloatImage& a_hdr, const image::FloatImage& ref_hdr, const image::FloatImage& bare_hdr) {
  const auto a = image::tonemap_to_srgb8(a_hdr, 1.0f), ref = image::tonemap_to_srgb8(ref_hdr, 1.0f),
             bare = image::tonemap_to_srgb8(bare_hdr, 1.0f);
  double se = 0, se_glass = 0;
  size_t n = 0, n_glass = 0;
  for (size_t p = 0; p < size_t(a_hdr.width) * a_hdr.height; ++p) {
      bool glass = false;
      for (size_t c = 0; c < 3; ++c) glass |= ref[p * 4 + c] != bare[p * 4 + c];
      for (size_t c = 0; c < 3; ++c) {
        const double d = (double(a[p * 4 + c]) - ref[p * 4 + c]) / 255.0;
        se += d * d, ++n;
        if (glass) se_glass += d * d, ++n_glass;
      }
  }
  return {std::sqrt(se / n), n_glass ? std::sqrt(se_glass / n_glass) : 0.0};
}

TEST_F(GlassGpuTest, DoubleRefractionIsNearerTheReferenceThanSingle) {
  const auto single = gpu(glass({}));
  const auto twice = gpu(glass({"techniques.refraction=double"}));
  const auto reference = trace::render_reference(glass({"techniques.refraction=reference"}));
  const auto bare = trace::render_reference(glass({"techniques.refraction=reference", "objects=[]"}));
  const Errors s1 = rmse(single, reference, bare), s2 = rmse(twice, reference, bare);
  const Errors floor = rmse(bare, reference, bare);  // leaving the glass out altogether
  std::printf("  sRGB RMSE against the reference, over the image / over the glass: single %.4f / %.4f, "
              "double %.4f / %.4f, no glass %.4f / %.4f\n",
              s1.rmse, s1.on_glass, s2.rmse, s2.on_glass, floor.rmse, floor.on_glass);
  EXPECT_GT(floor.on_glass, 0.05);  // the glass is there to be seen
  // Single refraction is no better than leaving the glass out: it misses the
  // sphere's inverted image. Double refraction finds it (Wyman 2005).
  EXPECT_LT(s2.on_glass, 0.75 * s1.on_glass);
  EXPECT_LT(s1.on_glass, 0.30);  // bounds with room over the figures measured, so that a regression shows
  EXPECT_LT(s2.on_glass, 0.15);
}

// The GPU and the reference agree where both are exact: a mirror sphere
// alone (the slab moved behind the camera, so no inter-reflection) reflects
// the environment, and with one sample per pixel in both, what is left is the
// GPU's resampled cube and its single-precision rays. Checks that the two
// render the same camera and environment conventions.
TEST_F(GlassGpuTest, AMirrorMatchesTheReference) {
  const std::vector<std::string> set = {"objects.0.material.type=mirror", "objects.1.position=[0,1,-60]",
                                        "techniques.reference.samples=1"};
  auto with = [&](std::vector<std::string> more) {
    more.insert(more.begin(), set.begin(), set.end());
    return more;
  };
  const auto g = gpu(glass(with({})));
  const auto reference = trace::render_reference(glass(with({"techniques.refraction=reference"})));
  const auto bare = trace::render_reference(glass({"techniques.refraction=reference", "objects=[]"}));
  const Errors e = rmse(g, reference, bare);
  std::printf("  a mirror, GPU vs reference: RMSE %.4f over the image, %.4f over the mirror\n", e.rmse, e.on_glass);
  EXPECT_LT(e.on_glass, 0.03);
}

glm::dvec3 smooth_sky(const glm::dvec3& d) {
  return {0.2 + 0.6 * (1 + d.x) * (1 + d.x) / 4, 0.2 + 0.6 * (1 + d.y) / 2, 0.2 + 0.6 * (1 + d.z) * (1 + d.z) / 4};
}

class GlassLookupTest : public VulkanTest {};  // needs no shared assets

TEST_F(GlassLookupTest, SingleRefractionIsTheSeedsLookup) {
  const FunctionEnv env("glass_single", smooth_sky);
  const glm::dvec3 eye(0, 0, -4), target(0, 0, 0), up(0, 1, 0);
  const int w = 48, h = 48;
  // techniques.fresnel from outside, written out here: exact (engine/optics),
  // Schlick with F0 = ((n - 1) / (n + 1))^2, and the Cg tutorial's form.
  const double ior = 1.5;
  const auto fresnel = [&](const std::string& model, double cos_i) {
    if (model == "exact") return optics::fresnel_exact(cos_i, ior);
    if (model == "cg") return std::clamp(0.1 + 0.7 * std::pow(1.0 - cos_i, 3.0), 0.0, 1.0);
    const double f0 = std::pow((ior - 1) / (ior + 1), 2.0);
    return f0 + (1 - f0) * std::pow(1.0 - cos_i, 5.0);
  };
  for (const auto& [model, dispersion] : std::vector<std::pair<std::string, double>>{
           {"exact", 0.0}, {"exact", 4.0}, {"schlick", 0.0}, {"cg", 4.0}}) {
    SCOPED_TRACE(model + " dispersion " + std::to_string(dispersion));
    const scene::Scene s = default_scene(
        w, h, {"environment.type=exr", "environment.path=" + env.path(), "water.model=none", "objects.0.radius=1",
               "objects.0.material.type=glass", "objects.0.material.thickness=2",
               "objects.0.material.dispersion=" + std::to_string(dispersion), "camera.position=[0,0,-4]",
               "camera.target=[0,0,0]", "camera.fov_y_deg=34", "techniques.fresnel=" + model,
               "techniques.cg.bias=0.1", "techniques.cg.scale=0.7", "techniques.cg.power=3"});
    const auto img = render::Renderer(ctx(), s).capture(0.0).radiance;
    const double spread = (ior - 1) * 0.025 * dispersion;
    int tested = 0;
    double worst = 0;
    for (int y = 2; y + 2 < h; ++y)
      for (int x = 2; x + 2 < w; ++x) {
        const glm::dvec3 d = pixel_ray(eye, target, up, 34, w, h, x, y);
        const auto t = hit_sphere(eye, d, {0, 0, 0}, 1.0);
        if (!t || glm::dot(glm::normalize(eye + d * *t), -d) < 0.3) continue;  // off it, or near its outline
        const glm::dvec3 n = glm::normalize(eye + d * *t);
        const double f = fresnel(model, glm::dot(n, -d));
        const glm::dvec3 r = d - 2.0 * glm::dot(d, n) * n;
        for (int c = 0; c < 3; ++c) {
          const auto tc = optics::refract(d, n, 1.0 / (ior + (c - 1) * spread));
          ASSERT_TRUE(tc.has_value());
          const double want = f * smooth_sky(r)[c] + (1 - f) * smooth_sky(glm::normalize(*tc))[c];
          const double e = std::abs(img.at(x, y, c) - want) / want;
          worst = std::max(worst, e);
          EXPECT_LT(e, 0.015) << "pixel " << x << "," << y << " channel " << c;
        }
        ++tested;
      }
    EXPECT_GT(tested, 500);
    std::printf("  %s, dispersion %.0f: %d pixels, worst relative error %.2e\n", model.c_str(), dispersion, tested, worst);
  }
}

TEST_F(GlassGpuTest, IndexOneShowsTheEnvironmentBehind) {
  // Exact Fresnel: with no change of index nothing is reflected. (Schlick's
  // form, with F0 = 0, still reflects (1 - cos)^5 at grazing angles: its own
  // error, for the error report to measure.)
  const auto with = gpu(glass({"objects.0.material.ior=1", "objects.1.material.ior=1",
                               "objects.1.material.attenuation_distance=0", "techniques.fresnel=exact"}));
  const auto without = gpu(glass({"objects=[]"}));
  double worst = 0;
  for (uint32_t y = 0; y < with.height; ++y)
    for (uint32_t x = 0; x < with.width; ++x)
      for (uint32_t c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(double(with.at(x, y, c)) - without.at(x, y, c)) /
                                    std::max(double(without.at(x, y, c)), 0.05));
  EXPECT_LT(worst, 0.02) << "relative: the object's interpolated view ray against the background's";
}

TEST_F(GlassGpuTest, ZeroDispersionIsTheNonDispersivePath) {
  // With water the glass also refracts it in screen space (techniques.screen_refraction).
  for (const char* water : {"water.model=none", "water.model=sines"})
    for (const char* mode : {"single", "double"}) {
      SCOPED_TRACE(std::string(mode) + ", " + water);
      const std::string m = std::string("techniques.refraction=") + mode;
      const auto zero = gpu(glass({m, water, "objects.0.material.dispersion=0"}));
      const auto tiny = gpu(glass({m, water, "objects.0.material.dispersion=1e-9"}));  // the per-channel path, same indices
      EXPECT_EQ(zero.data, tiny.data);
      const auto some = gpu(glass({m, water, "objects.0.material.dispersion=2"}));
      EXPECT_NE(zero.data, some.data);
    }
}

TEST_F(GlassGpuTest, ExtremeIndicesGrazingAndInsideStayFinite) {
  for (const char* mode : {"single", "double", "double,water"}) {
    // double,water: with water behind the glass, refracted in screen space (techniques.screen_refraction).
    const bool water = std::string(mode) == "double,water";
    const std::string m = std::string("techniques.refraction=") + (water ? "double" : mode);
    const std::string w = water ? "water.model=sines" : "water.model=none";
    for (const char* ior : {"1", "1.0001", "4"})
      for (const char* disp : {"0", "5"}) {
        SCOPED_TRACE(std::string(mode) + " ior " + ior + " dispersion " + disp);
        EXPECT_TRUE(rgb_stats(gpu(glass({m, w, std::string("objects.0.material.ior=") + ior,
                                         std::string("objects.0.material.dispersion=") + disp}, 64, 36)))
                        .finite);
      }
    // Grazing: the camera level with the sphere's edge; inside: at its centre.
    SCOPED_TRACE(mode);
    EXPECT_TRUE(rgb_stats(gpu(glass({m, w, "camera.position=[-2.1,1.0,-5]", "camera.target=[-2.1,1.0,0]"}, 64, 36))).finite);
    EXPECT_TRUE(rgb_stats(gpu(glass({m, w, "camera.position=[-1.1,1.0,0]", "camera.target=[0,1.0,3]"}, 64, 36))).finite);
  }
}

TEST_F(GlassGpuTest, TheBackFacePassExistsOnlyForDoubleRefraction) {
  auto has_back = [&](const std::vector<std::string>& set) {
    render::Renderer r(ctx(), glass(set, 32, 18));
    for (const auto& p : r.capture(0.0).passes)
      if (p.name == "glass_back") return true;
    return false;
  };
  EXPECT_FALSE(has_back({}));
  EXPECT_TRUE(has_back({"techniques.refraction=double"}));
  EXPECT_FALSE(has_back({"techniques.refraction=double", "objects.0.material.type=mirror",
                         "objects.1.material.type=mirror"}));
  EXPECT_FALSE(has_back({"techniques.refraction=double", "objects.0.material.thickness=0",
                         "objects.1.material.thickness=0"}));  // thin walls do not bend light
}

} // namespace
} // namespace snell::test
