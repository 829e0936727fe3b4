// A dynamic cube's six faces in one multiview pass, where the start-up
// self-test passes (engine/render/cube_multiview.hpp, techniques.cube_faces):
// - the mode the renderer picks on its own (auto) is multiview exactly where
//   a forced multiview cube equals the six-pass cube texel by texel, as this
//   test compares them itself: the self-test's verdict holds for the cube the
//   scene renders, on whatever device runs it (lavapipe 22.3 draws only view
//   0 of six, so here it is six passes); and view 0, which any device draws,
//   equals the six-pass face exactly, objects and all;
// - the passes each mode schedules, and the cases that rule multiview out
//   (water, blended objects, a policy that renders fewer than six faces a
//   frame, six-passes asked for), each named in cube_faces();
// - the self-test's report.
#include "engine/render/cube_multiview.hpp"
#include "engine/render/renderer.hpp"
#include "engine/scene/scene.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

namespace snell::test::cube_multiview {
namespace {

// A mirror ball with a cube map between two boxes, no water, the analytic sky.
scene::Scene ball(std::vector<std::string> set = {}) {
  const char* text = R"({
    "camera": { "position": [0, 1.2, -4.0], "target": [0, 1.0, 0], "fov_y_deg": 40 },
    "environment": { "type": "sky", "sun_direction": [0.3, 0.5, -0.8], "turbidity": 3 },
    "water": { "model": "none" },
    "render": { "width": 32, "height": 18 },
    "objects": [
      { "name": "ball", "shape": "sphere", "radius": 0.6, "position": [0, 1, 0], "material": { "type": "mirror" },
        "cube_map": { "update": "every-frame", "resolution": 16 } },
      { "name": "red", "shape": "box", "position": [2, 1, 0.5], "material": { "type": "opaque", "base_color": [0.8, 0.1, 0.1] } },
      { "name": "blue", "shape": "box", "position": [-1, 0.5, 2.5], "material": { "type": "opaque", "base_color": [0.1, 0.1, 0.8] } }
    ]
  })";
  return scene::load_scene_text(text, "cube_multiview.json", set);
}

std::vector<std::string> pass_names(render::Renderer& r) {
  std::vector<std::string> names;
  for (const auto& p : r.capture(0.0).passes) names.push_back(p.name);
  return names;
}
bool has(const std::vector<std::string>& names, const std::string& n) {
  return std::find(names.begin(), names.end(), n) != names.end();
}
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

class CubeMultiviewGpuTest : public VulkanTest {};

TEST_F(CubeMultiviewGpuTest, AutoIsMultiviewExactlyWhereItRendersTheSixPassCube) {
  if (!render::cube_multiview_supported(ctx())) GTEST_SKIP() << "no six-view multiview on " << ctx().device_name();
  render::Renderer six(ctx(), ball({"techniques.cube_faces=six-passes"}));
  render::Renderer forced(ctx(), ball({"techniques.cube_faces=multiview"}));
  render::Renderer automatic(ctx(), ball());
  six.capture(0.0), forced.capture(0.0), automatic.capture(0.0);
  const std::vector<float> a = six.read_dynamic_cube(0), b = forced.read_dynamic_cube(0);
  ASSERT_EQ(a.size(), b.size());
  const size_t face = a.size() / 6;
  std::array<size_t, 6> differing{};
  for (size_t i = 0; i < a.size(); i += 4) {
    bool same = true;
    for (size_t c = 0; c < 4; ++c) same = same && std::abs(a[i + c] - b[i + c]) <= 1e-4f * std::max(1.0f, std::abs(a[i + c]));
    differing[i / face] += !same;
  }
  size_t all = 0;
  for (const size_t n : differing) all += n;
  std::printf("  %s: forced multiview against six passes, %zu of %zu texels differ (by face %zu %zu %zu %zu %zu %zu); "
              "auto: %s\n",
              ctx().device_name().c_str(), all, a.size() / 4, differing[0], differing[1], differing[2], differing[3],
              differing[4], differing[5], automatic.cube_faces().c_str());
  EXPECT_EQ(automatic.cube_faces_multiview(), all == 0) << automatic.cube_faces();
  // View 0 is drawn wherever multiview draws at all (lavapipe draws only it):
  // there the six-view pipelines must give exactly what the face's own pass does.
  EXPECT_EQ(differing[0], 0u) << "+X, view 0";
  EXPECT_TRUE(contains(automatic.cube_faces(), "self-test")) << automatic.cube_faces();
  EXPECT_TRUE(forced.cube_faces_multiview());
  EXPECT_FALSE(six.cube_faces_multiview());
}

TEST_F(CubeMultiviewGpuTest, EachModeSchedulesItsPasses) {
  render::Renderer six(ctx(), ball({"techniques.cube_faces=six-passes"}));
  const auto s = pass_names(six);
  for (const char* f : {"px", "nx", "py", "ny", "pz", "nz"}) EXPECT_TRUE(has(s, fmt::format("cube_ball/{}/copy", f))) << f;
  EXPECT_FALSE(has(s, "cube_ball/multiview/copy"));
  EXPECT_EQ(six.cube_faces(), "six passes (techniques.cube_faces)");
  if (!render::cube_multiview_supported(ctx())) GTEST_SKIP() << "no six-view multiview on " << ctx().device_name();
  render::Renderer forced(ctx(), ball({"techniques.cube_faces=multiview"}));
  const auto m = pass_names(forced);
  for (const char* p : {"objects_opaque", "background", "copy"}) EXPECT_TRUE(has(m, fmt::format("cube_ball/multiview/{}", p))) << p;
  EXPECT_TRUE(has(m, "cube_ball/mip1"));
  EXPECT_FALSE(std::any_of(m.begin(), m.end(), [](const std::string& n) { return contains(n, "cube_ball/px/"); }));
}

TEST_F(CubeMultiviewGpuTest, WhatTheFacesHoldOrRenderRulesItOut) {
  const struct {
    std::vector<std::string> set;
    const char* why;
  } cases[] = {
      {{"techniques.cube_faces=multiview", "water.model=sines"}, "water or blended objects"},
      {{"techniques.cube_faces=multiview", "objects.1.material.type=transparent", "objects.1.material.alpha_mode=blend",
        "objects.1.material.alpha=0.5"},
       "water or blended objects"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(fmt::format("{}", fmt::join(c.set, " ")));
    render::Renderer r(ctx(), ball(c.set));
    EXPECT_FALSE(r.cube_faces_multiview());
    const std::string why = render::cube_multiview_supported(ctx()) ? c.why : "no six-view multiview";
    EXPECT_TRUE(contains(r.cube_faces(), why)) << r.cube_faces();
    EXPECT_TRUE(has(pass_names(r), "cube_ball/px/copy"));
  }
  if (!render::cube_multiview_supported(ctx())) GTEST_SKIP() << "no six-view multiview on " << ctx().device_name();
  // Two faces a frame: the first frame renders all six, in one pass; each
  // later one renders its two in passes of their own.
  render::Renderer r(ctx(), ball({"techniques.cube_faces=multiview", "objects.0.cube_map.update=\"faces-per-frame:2\""}));
  EXPECT_TRUE(has(pass_names(r), "cube_ball/multiview/copy"));
  const auto names = pass_names(r);
  EXPECT_TRUE(has(names, "cube_ball/px/copy")) << fmt::format("{}", fmt::join(names, " "));
  EXPECT_TRUE(has(names, "cube_ball/nx/copy"));
  EXPECT_FALSE(has(names, "cube_ball/multiview/copy"));
}

TEST(CubeMultiviewCheck, ReportsEachFacesDifferingTexels) {
  render::CubeMultiviewCheck c;
  EXPECT_FALSE(c.passed());
  EXPECT_EQ(c.describe(), "not run");
  c.size = 64;
  EXPECT_TRUE(c.passed());
  EXPECT_EQ(c.describe(), "passed at 64^2");
  c.differing[3] = 510, c.differing[5] = 416;
  EXPECT_FALSE(c.passed());
  EXPECT_EQ(c.describe(), "failed at 64^2: 926 texels differ (-Y 510, -Z 416)");
}

} // namespace
} // namespace snell::test::cube_multiview
