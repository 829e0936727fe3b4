// Planar mirrors (techniques.planar_mirrors: mirror<k>_mask, mirror<k>_view,
// engine/render/objects_module.cpp add_mirror_views, object.frag):
// - the mirror shows what a camera at the eye's mirror image sees: every
//   pixel of a vertical mirror (found by a ray-rectangle test in double, a
//   pixel clear of its outline and of the objects in front of it) equals the
//   pixel mirrored left to right in a render of the scene without the mirror
//   from the camera reflected in its plane (the objects, the sky and the sun
//   along the reflected rays), the water where the reflected ray meets it,
//   and a blended pane behind the camera;
// - nothing behind the mirror appears in it (the oblique near plane): a
//   sphere behind it leaves every mirror pixel as it is without the sphere;
// - the passes exist only for a plane-shaped mirror with the switch on.
#include "engine/render/renderer.hpp"
#include "tests/render/ray_box.hpp"
#include "tests/render/ray_sphere.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>

namespace snell::test {
namespace {

const glm::dvec3 kEye{1.5, 1.0, -6}, kTarget{0, 0.3, 2};
constexpr double kMirrorZ = 2, kMirrorY = 0.6, kHalfW = 1.5, kHalfH = 1.2;
constexpr const char* kMirror =
    R"({ "name": "mirror", "shape": "plane", "size": [3, 2.4], "position": [0, 0.6, 2], "rotation_deg": [-90, 0, 0], "material": { "type": "mirror" } })";
// In front of the mirror.
const glm::dvec3 kRed{0.8, 0.3, -1};
constexpr double kRedR = 0.5;
constexpr const char* kObjects =
    R"({ "name": "red", "shape": "sphere", "radius": 0.5, "position": [0.8, 0.3, -1], "material": { "type": "opaque", "base_color": [0.9, 0.1, 0.1] } },
       { "name": "box", "shape": "box", "size": [0.6, 0.6, 0.6], "position": [-0.9, 0.3, 0.5],
         "material": { "type": "opaque", "base_color": [0.1, 0.7, 0.2], "texture": "checker", "texture_scale": 4 } })";
const glm::dvec3 kBoxC{-0.9, 0.3, 0.5}, kBoxH{0.3, 0.3, 0.3};
// Behind the camera, facing the mirror: seen only in it, blended.
constexpr const char* kPane =
    R"({ "name": "pane", "shape": "plane", "size": [3, 1.6], "position": [0.5, 0.8, -8], "rotation_deg": [90, 0, 0],
         "material": { "type": "transparent", "base_color": [0.9, 0.2, 0.6], "roughness": 0.1, "alpha": 0.5 } })";
constexpr double kPaneZ = -8, kPaneX = 0.5, kPaneY = 0.8, kPaneHalfW = 1.5, kPaneHalfH = 0.8;
// Behind it.
constexpr const char* kBehind =
    R"({ "name": "behind", "shape": "sphere", "radius": 0.4, "position": [0.0, 0.6, 3.5], "material": { "type": "opaque", "base_color": [0.1, 0.1, 0.9] } })";

// Calm water below the mirror's lower edge (y = -0.6), seen in it below the
// horizon; the water reflects the environment only and shows nothing under
// it, as the mirror's view of it does, and has no waves: two projected
// grids of a plane (the camera's, the mirror's) raster the same surface.
constexpr const char* kCalmWater =
    R"({ "enabled": true, "height_m": -0.9, "waves": [], "reflection": { "enabled": false },
         "refraction": { "enabled": false } })";

scene::Scene make(glm::dvec3 eye, glm::dvec3 target, const std::vector<std::string>& objects,
                  std::vector<std::string> set, int w, int h, const std::string& water = R"({ "enabled": false })") {
  std::string list;
  for (const auto& o : objects) list += (list.empty() ? "" : ", ") + o;
  set.push_back(fmt::format("render.width={}", w));
  set.push_back(fmt::format("render.height={}", h));
  const std::string text = fmt::format(
      R"({{ "camera": {{ "position": [{}, {}, {}], "target": [{}, {}, {}], "fov_y_deg": 45 }},
           "environment": {{ "type": "sky", "sun_direction": [0.4, 0.5, -0.7] }},
           "water": {}, "objects": [{}] }})",
      eye.x, eye.y, eye.z, target.x, target.y, target.z, water, list);
  return scene::load_scene_text(text, "planar_mirror.json", set);
}

// The ray meets the mirror `inset` inside its outline, before anything in front of it.
bool on_mirror(glm::dvec3 d, double inset) {
  const double t = (kMirrorZ - kEye.z) / d.z;
  const glm::dvec3 p = kEye + t * d;
  return t > 0 && std::abs(p.x) < kHalfW - inset && std::abs(p.y - kMirrorY) < kHalfH - inset &&
         !hit_sphere(kEye, d, kRed, kRedR) && !hits_box(kEye, d, kBoxC, kBoxH);
}
// Every ray through the pixel's 3x3 neighbourhood meets the mirror clear of its outline.
bool well_inside(const scene::Camera& c, int w, int h, int x, int y) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (!on_mirror(pixel_ray(c.position, c.target, c.up, c.fov_y_deg, w, h, x + dx, y + dy), 0.02)) return false;
  return true;
}

class PlanarMirrorGpuTest : public VulkanTest {
protected:
  image::FloatImage gpu(const scene::Scene& s) { return render::Renderer(ctx(), s).capture(0.0).radiance; }
};

TEST_F(PlanarMirrorGpuTest, TheMirrorShowsWhatTheMirroredCameraSees) {
  const int w = 160, h = 120;
  const auto s = make(kEye, kTarget, {kMirror, kObjects}, {}, w, h);
  const auto img = gpu(s);
  // The eye and target reflected in the plane z = 2, the mirror left out.
  const auto reflect = [](glm::dvec3 p) { return glm::dvec3(p.x, p.y, 2 * kMirrorZ - p.z); };
  const auto seen = gpu(make(reflect(kEye), reflect(kTarget), {kObjects}, {}, w, h));
  size_t n = 0, objects = 0, over = 0;
  double worst = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!well_inside(s.camera, w, h, x, y)) continue;
      ++n;
      bool object = false;
      for (uint32_t k = 0; k < 3; ++k) {
        const double a = img.at(x, y, k), b = seen.at(w - 1 - x, y, k);
        const double rel = std::abs(a - b) / (1e-3 + std::abs(b));
        worst = std::max(worst, rel);
        over += rel > 2e-3;
      }
      object = img.at(x, y, 0) > 1.3f * img.at(x, y, 2) || img.at(x, y, 1) > 1.3f * img.at(x, y, 2);  // not the bluish sky
      objects += object;
    }
  std::printf("  %zu mirror pixels (%zu not the bluish sky); worst relative difference %.3g, %zu channels over 2e-3\n",
              n, objects, worst, over);
  EXPECT_GT(n, 1000u);
  EXPECT_GT(objects, 100u);
  // Edges of the reflected objects may land a pixel apart (one oblique projection against a plain one).
  EXPECT_LT(double(over) / (3.0 * n), 0.01);
}

// The mirror's pixels (well_inside) of `img` against the reflected camera's
// render `seen`, mirrored left to right: how many, how many of them have a
// reflected ray (from the point on the mirror) that `hits`, and the channels
// over 2e-3 relative among all and among those.
struct MirrorMatch {
  size_t n = 0, hit = 0, over = 0, hit_over = 0;
};
MirrorMatch match_mirror(const image::FloatImage& img, const image::FloatImage& seen, const scene::Camera& c, int w,
                         int h, const std::function<bool(glm::dvec3 on, glm::dvec3 d)>& hits) {
  MirrorMatch m;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!well_inside(c, w, h, x, y)) continue;
      glm::dvec3 d = pixel_ray(kEye, c.target, c.up, c.fov_y_deg, w, h, x, y);
      const glm::dvec3 on = kEye + ((kMirrorZ - kEye.z) / d.z) * d;
      d.z = -d.z;  // reflected in the plane z = kMirrorZ
      const bool hit = hits(on, d);
      ++m.n;
      m.hit += hit;
      for (uint32_t k = 0; k < 3; ++k) {
        const double a = img.at(x, y, k), b = seen.at(w - 1 - x, y, k);
        const bool off = std::abs(a - b) / (1e-3 + std::abs(b)) > 2e-3;
        m.over += off;
        m.hit_over += off && hit;
      }
    }
  return m;
}

glm::dvec3 reflected(glm::dvec3 p) { return {p.x, p.y, 2 * kMirrorZ - p.z}; }

// The mirror's view draws the water too (mirror<k>/water_grid and
// water_surface, stencil-tested in the view): the pixels whose reflected ray
// (reflected in double) meets the water before anything else show it as the
// camera mirrored in the plane sees it, as the pixels above the horizon show
// the sky.
TEST_F(PlanarMirrorGpuTest, TheMirrorShowsTheWaterTheMirroredCameraSees) {
  const int w = 160, h = 120;
  const auto s = make(kEye, kTarget, {kMirror, kObjects}, {}, w, h, kCalmWater);
  const auto m = match_mirror(gpu(s), gpu(make(reflected(kEye), reflected(kTarget), {kObjects}, {}, w, h, kCalmWater)),
                              s.camera, w, h, [](glm::dvec3 on, glm::dvec3 d) {
                                return d.y < 0 && !hit_sphere(on, d, kRed, kRedR) && !hits_box(on, d, kBoxC, kBoxH);
                              });
  std::printf("  %zu mirror pixels, %zu of them onto the water; %zu channels over 2e-3 (%zu on the water)\n", m.n,
              m.hit, m.over, m.hit_over);
  EXPECT_GT(m.hit, 300u);
  EXPECT_LT(double(m.over) / (3.0 * m.n), 0.01);
  EXPECT_LT(double(m.hit_over) / (3.0 * m.hit), 0.01);
}

// The mirror's view draws the blended objects over its own
// (mirror<k>/objects_blend, back to front from the mirrored eye): a
// half-transparent pane behind the camera shows in the mirror as the
// mirrored camera sees it, blended over what is behind it.
TEST_F(PlanarMirrorGpuTest, TheMirrorShowsTheBlendedObjectsTheMirroredCameraSees) {
  const int w = 160, h = 120;
  const auto s = make(kEye, kTarget, {kMirror, kObjects, kPane}, {}, w, h);
  const auto m = match_mirror(gpu(s), gpu(make(reflected(kEye), reflected(kTarget), {kObjects, kPane}, {}, w, h)),
                              s.camera, w, h, [](glm::dvec3 on, glm::dvec3 d) {
                                // The pane's plane, met 2 cm clear of its edge.
                                const glm::dvec3 p = on + ((kPaneZ - on.z) / d.z) * d;
                                return std::abs(p.x - kPaneX) < kPaneHalfW - 0.02 &&
                                       std::abs(p.y - kPaneY) < kPaneHalfH - 0.02;
                              });
  std::printf("  %zu mirror pixels, %zu of them onto the pane; %zu channels over 2e-3 (%zu on the pane)\n", m.n, m.hit,
              m.over, m.hit_over);
  EXPECT_GT(m.hit, 100u);
  EXPECT_LT(double(m.over) / (3.0 * m.n), 0.01);
  EXPECT_LT(double(m.hit_over) / (3.0 * m.hit), 0.01);
}

TEST_F(PlanarMirrorGpuTest, NothingBehindTheMirrorAppearsInIt) {
  const int w = 160, h = 120;
  const auto s = make(kEye, kTarget, {kMirror, kObjects}, {}, w, h);
  const auto without = gpu(s);
  const auto with = gpu(make(kEye, kTarget, {kMirror, kObjects, kBehind}, {}, w, h));
  size_t n = 0;
  double worst = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!on_mirror(pixel_ray(s.camera.position, s.camera.target, s.camera.up, s.camera.fov_y_deg, w, h, x, y), 0.0))
        continue;
      ++n;
      for (uint32_t k = 0; k < 3; ++k) worst = std::max(worst, double(std::abs(with.at(x, y, k) - without.at(x, y, k))));
    }
  std::printf("  %zu mirror pixels; worst difference %.3g\n", n, worst);
  EXPECT_GT(n, 1000u);
  EXPECT_LT(worst, 1e-6);
}

TEST_F(PlanarMirrorGpuTest, ItsPassesExistOnlyForAPlaneShapedMirror) {
  auto passes = [&](const std::vector<std::string>& objects, const std::vector<std::string>& set) {
    render::Renderer r(ctx(), make(kEye, kTarget, objects, set, 32, 24));
    int found = 0;
    for (const auto& p : r.capture(0.0).passes)
      found += p.name == "mirror0_mask" || p.name == "mirror0_view" || p.name == "mirror0/water_surface" ||
               p.name == "mirror0/objects_blend";
    return found;
  };
  // With water, the mirror's view draws it too; with a blended object, that.
  EXPECT_EQ(passes({kMirror, kObjects}, {"water.enabled=true", "water.height_m=-0.9"}), 3);
  EXPECT_EQ(passes({kMirror, kObjects, kPane}, {}), 3);
  EXPECT_EQ(passes({kMirror, kObjects}, {}), 2);
  EXPECT_EQ(passes({kMirror}, {}), 2);  // nothing else to mirror: the view is only cleared
  EXPECT_EQ(passes({kMirror, kObjects}, {"techniques.planar_mirrors=false"}), 0);
  EXPECT_EQ(passes({kMirror, kObjects}, {"objects.0.shape=box", "objects.0.size=[3, 0.05, 2.4]"}), 0);
  EXPECT_EQ(passes({kObjects}, {}), 0);
  // The camera behind the mirror sees its other side mirror, and nothing is NaN.
  render::Renderer r(ctx(), make({0.3, 0.8, 6}, {0, 0.6, 0}, {kMirror, kObjects, kBehind}, {}, 64, 48));
  EXPECT_TRUE(rgb_stats(r.capture(0.0).radiance).finite);
}

} // namespace
} // namespace snell::test
