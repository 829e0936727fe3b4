// Dynamic cube maps (objects.N.cube_map, engine/render/dynamic_cubes.hpp) on
// the device, against the reference ray tracer (engine/trace, which shares no
// code with the renderer) and against the scheduling rules:
// - every texel of a mirror ball's cube holds the scene without the ball
//   seen from its centre along the texel's direction (the Vulkan table's,
//   env_cube.hpp): the tracer's radiance along that ray in the scene without
//   the ball, where the other ball reflects the sky once, as the face draws
//   it. This pins the face cameras, their winding, the layer order and the copy;
// - two mirror balls reflecting each other: with cube maps the image is
//   nearer the tracer's (all inter-reflections) than with the sky alone;
// - passes exist only for enabled cubes, and a face draws the other objects
//   only when one can be seen in it (the tracer's rays through the face); "once" declares no face after the
//   first frame, "faces-per-frame:2" two faces a frame in turn, and the
//   ball still samples its cube (the history) every frame;
// - a blended pane shows in the faces where its outline is, and nowhere else.
#include "engine/image/image_error.hpp"
#include "engine/render/cube_camera.hpp"
#include "engine/render/env_cube.hpp"
#include "engine/render/renderer.hpp"
#include "engine/scene/scene.hpp"
#include "engine/trace/reference_tracer.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace snell::test {
namespace {

// Two mirror balls over no water in the analytic sky; ball 0 (a) has the
// cube map. b is beside the camera, out of its view, 4.3 m from a, and shows
// in a's front: a cube map is looked up from its centre, which is right for
// what is far and off by the parallax for what is near (most at a's rim).
scene::Scene two_balls(std::vector<std::string> set = {}, int w = 160, int h = 90) {
  const char* text = R"({
    "camera": { "position": [0.6, 1.3, -4.0], "target": [0.6, 1.0, 0], "fov_y_deg": 40 },
    "environment": { "type": "sky", "sun_direction": [0.3, 0.5, -0.8], "turbidity": 3 },
    "water": { "model": "none" },
    "objects": [
      { "name": "a", "shape": "sphere", "radius": 0.6, "position": [0, 1, 0], "material": { "type": "mirror" },
        "cube_map": { "update": "every-frame", "resolution": 48 } },
      { "name": "b", "shape": "sphere", "radius": 1.0, "position": [-2.5, 1.4, -3.5], "material": { "type": "mirror" } }
    ]
  })";
  set.push_back(fmt::format("render.width={}", w));
  set.push_back(fmt::format("render.height={}", h));
  return scene::load_scene_text(text, "two_balls.json", set);
}

class DynamicCubesGpuTest : public VulkanTest {};

TEST_F(DynamicCubesGpuTest, EveryTexelSeesTheSceneWithoutItsObjectFromItsCentre) {
  const scene::Scene s = two_balls();
  render::Renderer r(ctx(), s);
  r.capture(0.0);
  const std::vector<float> cube = r.read_dynamic_cube(0);
  const uint32_t n = r.dynamic_cube_size(0);
  ASSERT_EQ(cube.size(), size_t(6) * n * n * 4);
  scene::Scene without = s;
  without.objects.erase(without.objects.begin());
  const trace::TraceScene reference(without);
  const glm::dvec3 centre = s.objects[0].position;
  // Tolerance: the GPU's sky is a 128^2 cube looked up bilinearly; the ball's
  // outline falls between texels. So most texels agree closely, and a few
  // (the outline, the sun's disk) may not.
  size_t close = 0, on_ball = 0, on_ball_close = 0;
  double worst_sky = 0;
  for (uint32_t f = 0; f < 6; ++f)
    for (uint32_t y = 0; y < n; ++y)
      for (uint32_t x = 0; x < n; ++x) {
        const glm::dvec3 d = glm::normalize(render::vulkan_cube_direction(f, (x + 0.5) / n, (y + 0.5) / n));
        const glm::dvec3 want = trace::trace_ray(reference, trace::Ray{centre, d});
        const float* got = cube.data() + ((size_t(f) * n + y) * n + x) * 4;
        double err = 0;
        for (int c = 0; c < 3; ++c) err = std::max(err, std::abs(got[c] - want[c]) / (std::abs(want[c]) + 0.05));
        ASSERT_TRUE(std::isfinite(err)) << "face " << f << " texel " << x << ", " << y;
        const bool hits = reference.intersect(trace::Ray{centre, d}).has_value();
        if (err < 0.05) ++close;
        if (hits) ++on_ball, on_ball_close += err < 0.05;
        else worst_sky = std::max(worst_sky, err);
      }
  const size_t total = size_t(6) * n * n;
  std::printf("cube %ux%u x 6: %.2f%% of texels within 5%%; ball b covers %zu texels, %.2f%% of them within 5%%\n", n,
              n, 100.0 * close / total, on_ball, 100.0 * on_ball_close / std::max<size_t>(on_ball, 1));
  EXPECT_GT(on_ball, size_t(100));  // ball b is in view of ball a's cube
  EXPECT_GT(double(close) / total, 0.97);
  EXPECT_GT(double(on_ball_close) / on_ball, 0.85);
}

// sRGB RMSE over the pixels of ball a (`mask`).
double rmse_on_ball(const image::FloatImage& got, const image::FloatImage& ref, const std::vector<bool>& mask) {
  return image::srgb_error(got, ref, 1.0f, mask).rmse;
}

TEST_F(DynamicCubesGpuTest, ReflectingTheOtherBallIsNearerTheTracerThanTheSkyAlone) {
  // At 256 a side the cube resolves the sky as finely as the environment
  // cube (128) it resamples; at 48 its blur costs more than ball b gains.
  const scene::Scene with = two_balls({"objects.0.cube_map.resolution=256"});
  const scene::Scene sky_only = two_balls({"objects.0.cube_map.update=\"none\""});
  const image::FloatImage ref = trace::render_reference(two_balls({"techniques.reference.samples=2"}));
  // Ball a's pixels: where the pixel's ray meets it first (the tracer's intersection).
  const trace::TraceScene only_a([&] {
    scene::Scene a = two_balls();
    return a;
  }());
  std::vector<bool> mask(size_t(with.render.width) * with.render.height);
  size_t on_a = 0;
  const auto cam = render::camera_matrices(with.camera, double(with.render.width) / with.render.height);
  const glm::dmat4 inv = glm::inverse(cam.view_proj);
  for (int y = 0; y < with.render.height; ++y)
    for (int x = 0; x < with.render.width; ++x) {
      const glm::dvec4 p = inv * glm::dvec4(2.0 * (x + 0.5) / with.render.width - 1.0,
                                             2.0 * (y + 0.5) / with.render.height - 1.0, 0.5, 1.0);
      const glm::dvec3 d = glm::normalize(glm::dvec3(p) / p.w - cam.position);
      const auto hit = only_a.intersect(trace::Ray{cam.position, d});
      const bool a = hit && hit->object == 0;
      mask[size_t(y) * with.render.width + x] = a;
      on_a += a;
    }
  ASSERT_GT(on_a, size_t(500));
  const double e_cube = rmse_on_ball(render::Renderer(ctx(), with).capture(0.0).radiance, ref, mask);
  const double e_sky = rmse_on_ball(render::Renderer(ctx(), sky_only).capture(0.0).radiance, ref, mask);
  std::printf("ball a against the reference tracer, sRGB RMSE: with its cube map %.4f, the sky alone %.4f\n", e_cube,
              e_sky);
  EXPECT_LT(e_cube, 0.6 * e_sky);
}

std::vector<std::string> pass_names(render::Renderer& r) {
  std::vector<std::string> out;
  for (const auto& p : r.build_frame(0.0, true, std::nullopt).compiled.passes) out.push_back(p.name);
  return out;
}
size_t count_prefix(const std::vector<std::string>& names, const std::string& prefix) {
  return size_t(std::count_if(names.begin(), names.end(), [&](const std::string& n) { return n.rfind(prefix, 0) == 0; }));
}
bool has(const std::vector<std::string>& names, const std::string& n) {
  return std::find(names.begin(), names.end(), n) != names.end();
}

TEST_F(DynamicCubesGpuTest, FacesAreScheduledByTheUpdatePolicyOnly) {
  {  // disabled: no cube passes at all
    render::Renderer r(ctx(), two_balls({"objects.0.cube_map.update=\"none\""}));
    EXPECT_EQ(count_prefix(pass_names(r), "cube_"), 0u);
  }
  {  // every frame: six faces (the sky and a copy each, ball b where it can be seen), every frame
    const scene::Scene s = two_balls();
    render::Renderer r(ctx(), s);
    // The faces through which the tracer sees ball b from a's centre.
    scene::Scene only_b = s;
    only_b.objects.erase(only_b.objects.begin());
    const trace::TraceScene b(only_b);
    std::vector<std::string> sees_b;
    for (uint32_t f = 0; f < 6; ++f) {
      bool any = false;
      for (int y = 0; y < 32 && !any; ++y)
        for (int x = 0; x < 32 && !any; ++x)
          any = b.intersect(trace::Ray{s.objects[0].position,
                                       glm::normalize(render::vulkan_cube_direction(f, (x + 0.5) / 32, (y + 0.5) / 32))})
                    .has_value();
      if (any) sees_b.push_back(render::cube_face_name(f));
    }
    EXPECT_EQ(sees_b, (std::vector<std::string>{"nx", "nz"}));
    for (int frame = 0; frame < 2; ++frame) {
      const auto names = pass_names(r);
      std::vector<std::string> draws_b;
      for (uint32_t f = 0; f < 6; ++f) {
        const std::string face = fmt::format("cube_a/{}/", render::cube_face_name(f));
        EXPECT_TRUE(has(names, face + "copy")) << face;
        EXPECT_TRUE(has(names, face + "background")) << face;
        if (has(names, face + "objects_opaque")) draws_b.push_back(render::cube_face_name(f));
      }
      EXPECT_EQ(draws_b, sees_b) << "ball b is drawn only into the faces it can be seen in";
      // The sky and the copy in each face, ball b in two, and the mips 24^2 .. 1^2 of the 48^2 cube.
      EXPECT_EQ(count_prefix(names, "cube_a/"), 6u * 2u + sees_b.size() + 5u);
      for (int m = 1; m <= 5; ++m) EXPECT_TRUE(has(names, fmt::format("cube_a/mip{}", m))) << m;
    }
  }
  {  // once: the first frame renders the six faces, later frames none, and the ball still reads the cube
    render::Renderer r(ctx(), two_balls({"objects.0.cube_map.update=\"once\""}));
    const auto first = pass_names(r);
    EXPECT_GT(count_prefix(first, "cube_a/"), 6u * 2u);  // the sky and the copy in each face, and more
    // Only built, that frame filled nothing: the next renders the faces again.
    EXPECT_EQ(pass_names(r), first);
    r.capture(0.0);
    for (int frame = 1; frame < 3; ++frame) {
      const auto f = r.build_frame(0.0, true, std::nullopt);
      std::vector<std::string> names;
      for (const auto& p : f.compiled.passes) names.push_back(p.name);
      EXPECT_EQ(count_prefix(names, "cube_"), 0u) << frame;
      EXPECT_TRUE(has(names, "objects_opaque"));
    }
  }
  {  // two faces a frame, in turn
    render::Renderer r(ctx(), two_balls({"objects.0.cube_map.update=\"faces-per-frame:2\""}));
    EXPECT_EQ(count_prefix(pass_names(r), "cube_a/") > 0, true);
    r.capture(0.0);
    const char* expected[3][2] = {{"px", "nx"}, {"py", "ny"}, {"pz", "nz"}};
    for (int frame = 1; frame <= 3; ++frame) {
      const auto names = pass_names(r);
      // The schedule moves on only when a frame is submitted whole.
      EXPECT_EQ(pass_names(r), names) << frame;
      r.capture(0.0);
      size_t copies = 0;
      for (const auto& n : names) copies += n.size() > 5 && n.substr(n.size() - 5) == "/copy";
      EXPECT_EQ(copies, 2u) << frame;
      for (const char* face : expected[frame - 1]) EXPECT_TRUE(has(names, fmt::format("cube_a/{}/copy", face))) << frame;
    }
  }
}

TEST_F(DynamicCubesGpuTest, HistoryFramesAreValidationCleanAndKeepTheCube) {
  // Submitted frames with each policy: the faces not rendered keep their content.
  for (const char* update : {"every-frame", "faces-per-frame:1", "once"}) {
    render::Renderer r(ctx(), two_balls({fmt::format("objects.0.cube_map.update=\"{}\"", update)}, 64, 36));
    const auto first = r.capture(0.0).radiance;
    std::vector<float> cube0 = r.read_dynamic_cube(0);
    image::FloatImage last;
    for (int frame = 1; frame < 4; ++frame) last = r.capture(0.0).radiance;
    // A static scene: the same cube and the same image whatever the policy.
    const std::vector<float> cube3 = r.read_dynamic_cube(0);
    double worst = 0;
    for (size_t i = 0; i < cube0.size(); ++i) worst = std::max(worst, double(std::abs(cube0[i] - cube3[i])));
    EXPECT_LT(worst, 1e-6) << update;
    double worst_px = 0;
    for (size_t i = 0; i < first.data.size(); ++i) worst_px = std::max(worst_px, double(std::abs(first.data[i] - last.data[i])));
    EXPECT_LT(worst_px, 1e-6) << update;
  }
}

TEST_F(DynamicCubesGpuTest, BlendedObjectsShowInTheFacesWhereTheirOutlineIs) {
  // A half-transparent red pane 1.2 m above ball a, 1.2 m square: the cube's
  // texels whose direction from a's centre passes through the pane (with a
  // margin for the texel's footprint) change, and those that pass well
  // outside it do not. Its faces otherwise show only the sky and ball b.
  const std::vector<std::string> pane = {"objects.2.name=pane", "objects.2.shape=plane", "objects.2.size=[1.2, 1.2]",
                                         "objects.2.position=[0, 2.2, 0]", "objects.2.material.type=transparent",
                                         "objects.2.material.alpha=0.5", "objects.2.material.base_color=[1, 0.2, 0.2]",
                                         "objects.2.material.alpha_mode=blend"};
  render::Renderer with(ctx(), two_balls(pane, 64, 36));
  render::Renderer without(ctx(), two_balls({}, 64, 36));
  with.capture(0.0);
  without.capture(0.0);
  const std::vector<float> a = with.read_dynamic_cube(0), b = without.read_dynamic_cube(0);
  const uint32_t n = with.dynamic_cube_size(0);
  size_t inside = 0, inside_changed = 0, outside = 0, outside_changed = 0;
  for (uint32_t f = 0; f < 6; ++f)
    for (uint32_t y = 0; y < n; ++y)
      for (uint32_t x = 0; x < n; ++x) {
        const glm::dvec3 d = glm::normalize(render::vulkan_cube_direction(f, (x + 0.5) / n, (y + 0.5) / n));
        // Where the ray from (0, 1, 0) meets the pane's plane y = 2.2.
        const double s = d.y > 1e-6 ? 1.2 / d.y : -1;
        const double reach = s > 0 ? std::max(std::abs(s * d.x), std::abs(s * d.z)) : 1e9;
        const size_t k = ((size_t(f) * n + y) * n + x) * 4;
        double diff = 0;
        for (int c = 0; c < 3; ++c) diff = std::max(diff, double(std::abs(a[k + c] - b[k + c])));
        if (reach < 0.5) ++inside, inside_changed += diff > 0.02;
        if (reach > 0.75) ++outside, outside_changed += diff > 1e-5;
      }
  EXPECT_GT(inside, 100u);
  EXPECT_EQ(inside_changed, inside) << "texels through the pane";
  EXPECT_EQ(outside_changed, 0u) << "of " << outside << " texels beside it";
}

} // namespace
} // namespace snell::test
