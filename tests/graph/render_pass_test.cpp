// Declared render passes (engine/graph/render_pass.hpp): the load and store
// ops the compiler derives from the accesses and lifetimes, multisample
// resolves, several colour targets and layers, the dumps, and the errors
// that name the pass, the image and the declaration site.
#include "graph_test_util.hpp"

#include <nlohmann/json.hpp>

namespace snell::graph::test {
namespace {

using A = Access;
const ImageDesc kColor{VK_FORMAT_R16G16B16A16_SFLOAT, 8, 8};
const ImageDesc kDepth{VK_FORMAT_D32_SFLOAT, 8, 8};

// "color hdr DONT_CARE/STORE, depth scene_depth CLEAR/DONT_CARE" for one scheduled pass.
std::string ops(const CompiledGraph& cg, const std::string& pass) {
  const CompiledPass& p = pass_named(cg, pass);
  if (!p.render_pass) return "(none)";
  std::string s;
  auto one = [&](const char* role, const CompiledAttachment& a) {
    s += fmt::format("{}{} {} {}/{}", s.empty() ? "" : ", ", role, cg.images[a.image].name, load_op_string(a.load),
                     store_op_string(a.store));
    if (a.resolve != UINT32_MAX) s += " -> " + cg.images[a.resolve].name;
  };
  for (const auto& c : p.render_pass->color) one("color", c);
  if (p.render_pass->depth) one("depth", *p.render_pass->depth);
  return s;
}

// The frame's shape: opaque objects, water over them, the background behind
// both (depth tested read-only), the tone map into an imported display. The
// depth is a transient: the first writer clears it, a read-only test neither
// clears nor stores it, and it is not stored after its last writer's reader.
struct Frame {
  Graph g;
  ImageHandle depth = g.create_image("scene_depth", kDepth);
  ImageHandle hdr = g.create_image("hdr", kColor);
  ImageHandle out = g.import_image("display", kColor, {}, ExternalState{kFrag, kSampled, kReadL}, true);
  explicit Frame(bool opaque) {
    if (opaque) {
      auto p = g.add_pass("opaque", QueueType::Graphics);
      hdr = p.write(hdr, A::ColorAttachmentWrite);
      depth = p.write(depth, A::DepthStencilWrite);
      p.render_pass({.color = {{hdr}}, .depth = DepthAttachment{depth}});
    }
    auto water = g.add_pass("water", QueueType::Graphics);
    hdr = water.write(hdr, opaque ? A::ColorAttachmentReadWrite : A::ColorAttachmentWrite);
    depth = water.write(depth, A::DepthStencilWrite);
    water.render_pass({.color = {{hdr}}, .depth = DepthAttachment{depth}});
    auto background = g.add_pass("background", QueueType::Graphics);
    background.read(depth, A::DepthStencilRead);
    hdr = background.write(hdr, A::ColorAttachmentReadWrite);
    background.render_pass({.color = {{hdr}}, .depth = DepthAttachment{depth}});
    auto tonemap = g.add_pass("tonemap", QueueType::Graphics);
    tonemap.read(hdr, A::SampledFragment);
    out = tonemap.write(out, A::ColorAttachmentWrite);
    tonemap.render_pass({.color = {{out, Load::Discard}}});
  }
};

TEST(RenderPass, SharedDepthIsClearedFirstTestedReadOnlyAndNotStoredAfterItsLastUse) {
  Frame f(true);
  const CompiledGraph cg = f.g.compile();
  EXPECT_EQ(ops(cg, "opaque"), "color hdr DONT_CARE/STORE, depth scene_depth CLEAR/STORE");
  EXPECT_EQ(ops(cg, "water"), "color hdr LOAD/STORE, depth scene_depth LOAD/STORE");
  EXPECT_EQ(ops(cg, "background"), "color hdr LOAD/STORE, depth scene_depth LOAD/NONE");  // the tone map samples hdr
  EXPECT_EQ(ops(cg, "tonemap"), "color display DONT_CARE/STORE");  // an output: stored
  const auto& bg = *pass_named(cg, "background").render_pass;
  EXPECT_EQ(bg.depth->layout, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
  EXPECT_EQ(bg.color[0].layout, kColorL);
  EXPECT_EQ(bg.width, 8u);
  EXPECT_EQ(bg.height, 8u);
  EXPECT_EQ(bg.layers, 1u);
}

TEST(RenderPass, WithoutTheOpaquePassTheWaterClearsTheDepthAndDoesNotLoadColour) {
  Frame f(false);
  const CompiledGraph cg = f.g.compile();
  EXPECT_EQ(ops(cg, "water"), "color hdr DONT_CARE/STORE, depth scene_depth CLEAR/STORE");
}

TEST(RenderPass, AnImportedTargetIsLoadedUnlessThePassCoversIt) {
  Graph g;
  auto out = g.import_image("display", kColor, {}, ExternalState{kFrag, kSampled, kReadL}, true);
  auto p = g.add_pass("overlay", QueueType::Graphics);
  out = p.write(out, A::ColorAttachmentReadWrite);
  p.render_pass({.color = {{out}}});
  EXPECT_EQ(ops(g.compile(), "overlay"), "color display LOAD/STORE");
}

TEST(RenderPass, MultisampledColourResolvesAndIsNotStoredWhenNothingReadsItLater) {
  Graph g;
  const ImageDesc ms{VK_FORMAT_R16G16B16A16_SFLOAT, 8, 8, 1, 1, VK_SAMPLE_COUNT_4_BIT};
  const ImageDesc msz{VK_FORMAT_D32_SFLOAT, 8, 8, 1, 1, VK_SAMPLE_COUNT_4_BIT};
  auto color = g.create_image("hdr_ms", ms);
  auto depth = g.create_image("depth_ms", msz);
  auto hdr = g.import_image("hdr", kColor, {}, ExternalState{kFrag, kSampled, kReadL}, true);
  auto p = g.add_pass("draw", QueueType::Graphics);
  color = p.write(color, A::ColorAttachmentWrite);
  depth = p.write(depth, A::DepthStencilWrite);
  hdr = p.write(hdr, A::ResolveWrite);
  p.render_pass({.color = {{color, Load::Clear, {}, hdr}}, .depth = DepthAttachment{depth}});
  const CompiledGraph cg = g.compile();
  EXPECT_EQ(ops(cg, "draw"), "color hdr_ms CLEAR/DONT_CARE -> hdr, depth depth_ms CLEAR/DONT_CARE");
  EXPECT_EQ(pass_named(cg, "draw").render_pass->color[0].resolve_layout, kColorL);
}

// Two colour targets over the six layers of a cube, and multiview over four of them.
TEST(RenderPass, SeveralColourTargetsOverLayers) {
  Graph g;
  const ImageDesc cube{VK_FORMAT_R16G16B16A16_SFLOAT, 8, 8, 6, 3, VK_SAMPLE_COUNT_1_BIT, true};
  auto a = g.create_image("a", cube);
  auto b = g.import_image("b", cube, {}, ExternalState{kFrag, kSampled, kReadL}, true);
  auto p = g.add_pass("faces", QueueType::Graphics);
  a = p.write(a, A::ColorAttachmentWrite, Subresource{1, 1, 0, 6});
  b = p.write(b, A::ColorAttachmentWrite, Subresource{1, 1, 0, 6});
  p.render_pass({.color = {{a, Load::Clear, {{1.0f, 2.0f, 3.0f, 4.0f}}}, {b}}});
  auto q = g.add_pass("views", QueueType::Graphics);
  b = q.write(b, A::ColorAttachmentReadWrite, Subresource{0, 1, 2, 4});
  q.render_pass({.color = {{b}}, .view_mask = 0b1011});
  auto s = g.add_pass("sample", QueueType::Graphics);
  s.read(a, A::SampledFragment, Subresource{1, 1, 0, 6});
  b = s.write(b, A::ColorAttachmentWrite, Subresource{2, 1, 0, 1});
  const CompiledGraph cg = g.compile();
  const CompiledRenderPass& rp = *pass_named(cg, "faces").render_pass;
  ASSERT_EQ(rp.color.size(), 2u);
  EXPECT_EQ(ops(cg, "faces"), "color a CLEAR/STORE, color b LOAD/STORE");
  EXPECT_EQ(rp.width, 4u);  // mip 1 of 8x8
  EXPECT_EQ(rp.height, 4u);
  EXPECT_EQ(rp.layers, 6u);
  EXPECT_EQ(rp.view_mask, 0u);
  EXPECT_EQ(rp.color[0].range, (Subresource{1, 1, 0, 6}));
  EXPECT_EQ(rp.color[0].clear.color.float32[2], 3.0f);
  const CompiledRenderPass& mv = *pass_named(cg, "views").render_pass;
  EXPECT_EQ(mv.layers, 1u);  // multiview: layerCount 1
  EXPECT_EQ(mv.view_mask, 0b1011u);
  EXPECT_EQ(mv.color[0].range, (Subresource{0, 1, 2, 4}));
}

TEST(RenderPass, DumpsListEachAttachmentsOps) {
  Frame f(true);
  const CompiledGraph cg = f.g.compile();
  const std::string dot = to_dot(cg);
  EXPECT_NE(dot.find("label=\"#2 background\\nGraphics\\ncolor hdr: LOAD/STORE\\ndepth scene_depth: LOAD/NONE\""),
            std::string::npos)
      << dot;
  const auto j = to_json(cg);
  const auto& rp = j["passes"][0]["render_pass"];
  EXPECT_EQ(rp["depth"]["load"], "CLEAR");
  EXPECT_EQ(rp["depth"]["store"], "STORE");
  EXPECT_EQ(rp["color"][0]["name"], "hdr");
  EXPECT_EQ(rp["color"][0]["load"], "DONT_CARE");
  EXPECT_FALSE(j["passes"][0].contains("render_pass") && j["passes"][3]["render_pass"]["depth"] != nullptr);
}

// Each message names the pass, the image and the line of the declaration.
void expect_error(Graph& g, const std::vector<std::string>& parts) {
  try {
    g.compile();
    ADD_FAILURE() << "compiled";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("render_pass_test.cpp:"), std::string::npos) << m;
    for (const auto& p : parts) EXPECT_NE(m.find(p), std::string::npos) << "missing '" << p << "' in: " << m;
  }
}

TEST(RenderPassErrors, AnAttachmentThePassDoesNotAccessAsOne) {
  Graph g;
  auto hdr = g.create_image("hdr", kColor);
  auto out = g.import_image("display", kColor, {}, present_final(), true);
  auto w = g.add_pass("writer", QueueType::Graphics);
  hdr = w.write(hdr, A::ColorAttachmentWrite);
  w.render_pass({.color = {{hdr}}});
  auto p = g.add_pass("tonemap", QueueType::Graphics);
  p.read(hdr, A::SampledFragment);
  out = p.write(out, A::ColorAttachmentWrite);
  p.render_pass({.color = {{hdr}}});  // should be `out`
  expect_error(g, {"pass 'tonemap'", "image 'hdr'", "colour attachment", "ColorAttachmentWrite"});
}

TEST(RenderPassErrors, MismatchedExtentsOrSamples) {
  Graph g;
  auto a = g.import_image("a", kColor, {}, present_final(), true);
  auto z = g.create_image("z", {VK_FORMAT_D32_SFLOAT, 4, 4});
  auto p = g.add_pass("draw", QueueType::Graphics);
  a = p.write(a, A::ColorAttachmentWrite);
  z = p.write(z, A::DepthStencilWrite);
  p.render_pass({.color = {{a}}, .depth = DepthAttachment{z}});
  expect_error(g, {"pass 'draw'", "image 'z'", "4x4", "8x8"});

  Graph h;
  auto c = h.import_image("c", kColor, {}, present_final(), true);
  auto m = h.create_image("m", {VK_FORMAT_D32_SFLOAT, 8, 8, 1, 1, VK_SAMPLE_COUNT_4_BIT});
  auto q = h.add_pass("draw", QueueType::Graphics);
  c = q.write(c, A::ColorAttachmentWrite);
  m = q.write(m, A::DepthStencilWrite);
  q.render_pass({.color = {{c}}, .depth = DepthAttachment{m}});
  expect_error(h, {"image 'm'", "4 samples", "have 1"});
}

TEST(RenderPassErrors, ClearingAReadOnlyDepthOrDiscardingWhatThePassBlendsOver) {
  Frame f(true);
  auto p = f.g.add_pass("late", QueueType::Graphics);
  p.read(f.depth, A::DepthStencilRead);
  f.hdr = p.write(f.hdr, A::ColorAttachmentReadWrite);
  p.side_effect();
  p.render_pass({.color = {{f.hdr}}, .depth = DepthAttachment{f.depth, Load::Clear}});
  expect_error(f.g, {"pass 'late'", "image 'scene_depth'", "read-only"});

  Frame h(true);
  auto q = h.g.add_pass("late", QueueType::Graphics);
  h.hdr = q.write(h.hdr, A::ColorAttachmentReadWrite);
  q.side_effect();
  q.render_pass({.color = {{h.hdr, Load::Discard}}});
  expect_error(h.g, {"pass 'late'", "image 'hdr'", "discarded", "ColorAttachmentReadWrite"});
}

// Caught where the access is declared, before any render pass is compiled.
TEST(RenderPassErrors, BlendingOverWhatNothingWrote) {
  Graph g;
  auto hdr = g.create_image("hdr", kColor);
  auto p = g.add_pass("blend", QueueType::Graphics);
  hdr = p.write(hdr, A::ColorAttachmentReadWrite);
  p.side_effect();
  p.render_pass({.color = {{hdr}}});
  expect_error(g, {"pass 'blend'", "image 'hdr'", "no pass wrote it"});
}

TEST(RenderPassErrors, DeclaredTwiceOnAComputePassOrWithViewsBeyondTheLayers) {
  Graph g;
  auto a = g.import_image("a", kColor, {}, present_final(), true);
  auto p = g.add_pass("draw", QueueType::Graphics);
  a = p.write(a, A::ColorAttachmentWrite);
  p.render_pass({.color = {{a}}});
  p.render_pass({.color = {{a}}});
  expect_error(g, {"pass 'draw'", "second render pass"});

  Graph h;
  auto b = h.import_image("b", kColor, {}, present_final(), true);
  auto c = h.add_pass("compute", QueueType::Compute);
  b = c.write(b, A::StorageImageWriteCompute);
  c.render_pass({.color = {{b}}});
  expect_error(h, {"pass 'compute'", "Compute pass has no render pass"});

  Graph k;
  auto d = k.import_image("d", {VK_FORMAT_R16G16B16A16_SFLOAT, 8, 8, 2}, {}, present_final(), true);
  auto v = k.add_pass("views", QueueType::Graphics);
  d = v.write(d, A::ColorAttachmentWrite);
  v.render_pass({.color = {{d}}, .view_mask = 0b100});
  expect_error(k, {"pass 'views'", "view mask 0x4", "2 layers"});
}

} // namespace
} // namespace snell::graph::test
