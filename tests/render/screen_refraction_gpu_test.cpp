// Glass refracting what is drawn behind it (techniques.screen_refraction:
// passes/glass_backdrop_pass, objects_glass, object.frag's arriving()):
// - an object in front of the glass never appears in it: a glass sphere with
//   an opaque box between it and the camera renders every pixel that the box
//   does not cover (found here by a ray-box test in double, with a pixel's
//   margin) as it renders without the box. Some of the refracted rays do land
//   on the box in screen space; the depth rejection turns them away;
// - an object behind the glass appears in it as the reference tracer sees
//   it: with a gold ball behind a glass pane, the sRGB RMSE against the
//   tracer over the glass's pixels is under 0.6 of that with the environment
//   alone for double refraction, and under 0.9 for single. Behind a glass ball
//   (a lens) the figures are printed, not bounded: see the README;
// - scheduling: glass_backdrop and objects_glass exist only in single-sample
//   frames with glass and something else for it to refract (another object
//   or the water), and with the switch on.
#include "engine/image/tonemap.hpp"
#include "engine/render/renderer.hpp"
#include "engine/trace/reference_tracer.hpp"
#include "tests/render/ray_box.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>

namespace snell::test {
namespace {

constexpr const char* kCamera =
    R"("camera": { "position": [0, 0.3, -6], "target": [0, 0, 0], "fov_y_deg": 40 },
    "environment": { "type": "sky", "sun_direction": [0.4, 0.5, -0.7] },
    "water": { "enabled": false })";
constexpr const char* kGlass =
    R"({ "name": "glass", "shape": "sphere", "radius": 1, "position": [0, 0, 0], "material": { "type": "glass", "ior": 1.5, "thickness": 2 } })";
// Behind the camera: never seen, but an object besides the glass, so the screen refraction is scheduled.
constexpr const char* kUnseen =
    R"({ "name": "unseen", "shape": "sphere", "radius": 0.1, "position": [0, 0, -30], "material": { "type": "opaque" } })";
// Between the camera and the glass's right-hand side (+x is on the left of a camera looking down +z).
const glm::dvec3 kBoxCentre{-0.75, 0.1, -2.6}, kBoxHalf{0.25, 0.35, 0.25};
const std::string kBox = fmt::format(
    R"({{ "name": "front", "shape": "box", "size": [{}, {}, {}], "position": [{}, {}, {}],
          "material": {{ "type": "opaque", "base_color": [0.9, 0.05, 0.05] }} }})",
    2 * kBoxHalf.x, 2 * kBoxHalf.y, 2 * kBoxHalf.z, kBoxCentre.x, kBoxCentre.y, kBoxCentre.z);

scene::Scene make(const std::vector<std::string>& objects, std::vector<std::string> set, int w, int h) {
  std::string list;
  for (const auto& o : objects) list += (list.empty() ? "" : ", ") + o;
  set.push_back(fmt::format("render.width={}", w));
  set.push_back(fmt::format("render.height={}", h));
  return scene::load_scene_text(fmt::format("{{ {}, \"objects\": [{}] }}", kCamera, list), "screen_refraction.json", set);
}

class ScreenRefractionGpuTest : public VulkanTest {
protected:
  image::FloatImage gpu(const scene::Scene& s) { return render::Renderer(ctx(), s).capture(0.0).radiance; }
};

TEST_F(ScreenRefractionGpuTest, AnObjectInFrontOfTheGlassNeverAppearsInIt) {
  const int w = 128, h = 96;
  for (const char* mode : {"single", "double"}) {
    SCOPED_TRACE(mode);
    const std::string m = fmt::format("techniques.refraction={}", mode);
    const auto with = gpu(make({kGlass, kUnseen, kBox}, {m}, w, h));
    const auto without = gpu(make({kGlass, kUnseen}, {m}, w, h));
    const auto s = make({}, {}, w, h);
    const auto& c = s.camera;
    size_t compared = 0, covered = 0, glass = 0;
    double worst = 0;
    const auto sky = gpu(make({kUnseen}, {}, w, h));
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        bool near_box = false;  // the box covers this pixel or a neighbour
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            near_box |= hits_box(c.position, pixel_ray(c.position, c.target, c.up, c.fov_y_deg, w, h, x + dx, y + dy),
                                 kBoxCentre, kBoxHalf);
        if (near_box) {
          ++covered;
          continue;
        }
        ++compared;
        bool on_glass = false;
        for (uint32_t k = 0; k < 3; ++k) {
          const double a = with.at(x, y, k), b = without.at(x, y, k);
          worst = std::max(worst, std::abs(a - b) / (1e-3 + std::abs(b)));
          on_glass |= std::abs(b - sky.at(x, y, k)) > 1e-6;
        }
        glass += on_glass;
      }
    std::printf("  %s: %zu pixels compared (%zu on the glass), %zu near the box; worst relative difference %.3g\n", mode,
                compared, glass, covered, worst);
    EXPECT_GT(glass, 1000u);
    EXPECT_GT(covered, 150u);
    EXPECT_LT(worst, 1e-5);
  }
}

// sRGB RMSE over the pixels where `ref` differs from `bare` (the glass's).
double rmse_on(const image::FloatImage& a_hdr, const image::FloatImage& ref_hdr, const image::FloatImage& bare_hdr) {
  const auto a = image::tonemap_to_srgb8(a_hdr, 1.0f), ref = image::tonemap_to_srgb8(ref_hdr, 1.0f),
             bare = image::tonemap_to_srgb8(bare_hdr, 1.0f);
  double se = 0;
  size_t n = 0;
  for (size_t p = 0; p < size_t(a_hdr.width) * a_hdr.height; ++p) {
    bool glass = false;
    for (size_t k = 0; k < 3; ++k) glass |= ref[p * 4 + k] != bare[p * 4 + k];
    if (!glass) continue;
    for (size_t k = 0; k < 3; ++k) {
      const double d = (double(a[p * 4 + k]) - ref[p * 4 + k]) / 255.0;
      se += d * d, ++n;
    }
  }
  return n ? std::sqrt(se / n) : 1e9;
}

// The sRGB RMSE over the glass against the reference, with and without screen refraction.
struct Against {
  double on, off;
};
Against against_reference(const std::function<image::FloatImage(const scene::Scene&)>& gpu, const std::string& glass,
                          const std::string& mode, int w, int h) {
  const std::string gold =
      R"({ "name": "gold", "shape": "sphere", "radius": 1.2, "position": [0.2, 0.1, 3.5], "material": { "type": "metal", "metal": "gold", "roughness": 0 } })";
  const auto ref = trace::render_reference(make({glass, gold}, {"techniques.refraction=reference"}, w, h));
  const auto bare = trace::render_reference(make({gold}, {"techniques.refraction=reference"}, w, h));
  const std::string m = "techniques.refraction=" + mode;
  return {rmse_on(gpu(make({glass, gold}, {m}, w, h)), ref, bare),
          rmse_on(gpu(make({glass, gold}, {m, "techniques.screen_refraction=false"}, w, h)), ref, bare)};
}

TEST_F(ScreenRefractionGpuTest, AnObjectBehindTheGlassAppearsAsTheTracerSeesIt) {
  // A pane: the screen-space lookup follows the refracted ray nearly exactly.
  const std::string pane =
      R"({ "name": "pane", "shape": "box", "size": [2.4, 1.8, 0.1], "position": [0, 0, 0], "rotation_deg": [0, 25, 0],
           "material": { "type": "glass", "ior": 1.5, "thickness": 0.1 } })";
  const auto render = [&](const scene::Scene& s) { return gpu(s); };
  for (const char* mode : {"single", "double"}) {
    SCOPED_TRACE(mode);
    const Against pane_e = against_reference(render, pane, mode, 96, 72);
    // A ball lens: the backdrop is shaded for the camera's rays, not the
    // lens's, and the lookup keeps to screen space; reported, not bounded.
    const Against ball_e = against_reference(render, kGlass, mode, 96, 72);
    std::printf("  %s: sRGB RMSE over the glass against the reference, screen refraction / environment only: "
                "pane %.4f / %.4f, ball %.4f / %.4f\n",
                mode, pane_e.on, pane_e.off, ball_e.on, ball_e.off);
    // Double refraction leaves the pane along the ray's own direction, so the
    // lookup is nearly exact (what remains is the gold's sun lobe and the
    // pane's edges); single refraction leaves it bent, and gains less.
    EXPECT_LT(pane_e.on, (std::string(mode) == "double" ? 0.6 : 0.9) * pane_e.off);
  }
}

TEST_F(ScreenRefractionGpuTest, ItIsScheduledOnlyWhereTheGlassHasSomethingToRefract) {
  auto scheduled = [&](const std::vector<std::string>& objects, const std::vector<std::string>& set) {
    render::Renderer r(ctx(), make(objects, set, 32, 24));
    int found = 0;
    for (const auto& p : r.capture(0.0).passes) found += p.name == "glass_backdrop" || p.name == "objects_glass";
    EXPECT_TRUE(found == 0 || found == 2) << found;
    return found == 2;
  };
  EXPECT_TRUE(scheduled({kGlass, kUnseen}, {}));
  EXPECT_TRUE(scheduled({kGlass}, {"water.enabled=true"}));                       // the water behind it
  EXPECT_FALSE(scheduled({kGlass}, {}));                                         // the environment only
  EXPECT_FALSE(scheduled({kUnseen}, {}));                                        // no glass
  EXPECT_FALSE(scheduled({kGlass, kUnseen}, {"techniques.screen_refraction=false"}));
  EXPECT_FALSE(scheduled({kGlass, kUnseen}, {"render.msaa=4"}));                 // single-sample frames only
}

} // namespace
} // namespace snell::test
