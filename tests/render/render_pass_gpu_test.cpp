// Declared render passes on the device (engine/graph/render_pass.hpp): two
// colour targets from one draw, and a layered clear of two cubes' six faces
// at one mip, every texel read back and compared with what the shader
// (tests/render/shaders/two_targets.frag) or the clear writes there. Validation and synchronization validation are on, so a load
// or store op, layout or attachment count the graph got wrong fails too.
#include "engine/render/executor.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/graph_import.hpp"
#include "engine/render/upload.hpp"
#include "engine/vk/pipeline.hpp"
#include "shaders/fullscreen.vert.spv.h"
#include "shaders/two_targets.frag.spv.h"
#include "tests/render/image_readback.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <array>
#include <cstring>
#include <functional>
#include <vector>

namespace snell::test::render_pass {
namespace {

class RenderPassGpuTest : public VulkanTest {};

constexpr VkFormat kFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr uint32_t kSize = 8;

vk::Pipeline two_targets(const vk::Context& ctx, uint32_t view_mask) {
  vk::GraphicsPipelineDesc d;
  d.vertex_spirv = snell_spv_fullscreen_vert;
  d.fragment_spirv = snell_spv_two_targets_frag;
  d.color_formats = {kFormat, kFormat};
  d.view_mask = view_mask;
  return vk::make_graphics_pipeline(ctx, "two_targets", d);
}

// Every texel of mip `mip` (all its layers), as floats.
std::vector<float> read_back(const vk::Context& ctx, render::Executor& executor, const vk::Image& image, uint32_t mip) {
  const std::vector<uint8_t> bytes = read_mip(ctx, executor, image, mip, 16);
  std::vector<float> out(bytes.size() / sizeof(float));
  std::memcpy(out.data(), bytes.data(), bytes.size());
  return out;
}

// What two_targets.frag writes at pixel (x, y) of view v into target 0 and 1.
std::array<float, 4> expected(int target, uint32_t x, uint32_t y, uint32_t v) {
  const float fx = float(x) + 0.5f, fy = float(y) + 0.5f;
  if (target == 0) return {fx, fy, float(v), 1.0f};
  return {2.0f * fy, 2.0f * fx, 0.5f, 10.0f + float(v)};
}

void expect_texels(const std::vector<float>& got, uint32_t size, uint32_t layers, const char* what,
                   const std::function<std::array<float, 4>(uint32_t x, uint32_t y, uint32_t layer)>& want) {
  int bad = 0;
  for (uint32_t l = 0; l < layers; ++l)
    for (uint32_t y = 0; y < size; ++y)
      for (uint32_t x = 0; x < size; ++x) {
        const float* t = got.data() + ((size_t(l) * size + y) * size + x) * 4;
        const auto w = want(x, y, l);
        for (int c = 0; c < 4; ++c)
          if (t[c] != w[c] && bad++ < 8)
            ADD_FAILURE() << what << " layer " << l << " texel " << x << "," << y << " channel " << c << ": " << t[c]
                          << " where " << w[c];
      }
  EXPECT_EQ(bad, 0) << what;
}

vk::Image target(const vk::Context& ctx, uint32_t layers, uint32_t mips, const char* name) {
  vk::ImageSpec spec{kFormat, kSize, kSize, layers, mips, VK_SAMPLE_COUNT_1_BIT, layers == 6,
                     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
  return vk::Image(ctx, spec, name);
}

TEST_F(RenderPassGpuTest, OneDrawWritesTwoColourTargets) {
  render::Executor executor(ctx());
  const vk::Image a = target(ctx(), 1, 1, "a"), b = target(ctx(), 1, 1, "b");
  const vk::Pipeline pipeline = two_targets(ctx(), 0);
  graph::Graph g;
  auto ha = render::import_owned(g, "a", a, {}, render::kSampledInFragment, true);
  auto hb = render::import_owned(g, "b", b, {}, render::kSampledInFragment, true);
  auto pass = g.add_pass("two_targets", graph::QueueType::Graphics);
  ha = pass.write(ha, graph::Access::ColorAttachmentWrite);
  hb = pass.write(hb, graph::Access::ColorAttachmentWrite);
  pass.render_pass({.color = {{ha, graph::Load::Discard}, {hb, graph::Load::Discard}}});
  pass.execute([&](const graph::PassResources& r, VkCommandBuffer cmd) {
    r.begin_rendering(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.pipeline);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);
  });
  const auto cg = g.compile();
  ASSERT_EQ(cg.passes[0].render_pass->color.size(), 2u);
  render::run_once(ctx(), executor, g);
  expect_texels(read_back(ctx(), executor, a, 0), kSize, 1, "target 0",
                [](uint32_t x, uint32_t y, uint32_t) { return expected(0, x, y, 0); });
  expect_texels(read_back(ctx(), executor, b, 0), kSize, 1, "target 1",
                [](uint32_t x, uint32_t y, uint32_t) { return expected(1, x, y, 0); });
}

// One layered render pass, no draw, clears the six faces of mip 1 of two
// cubes to two colours, and leaves mip 0 as a first pass drew it.
// (Multiview: lavapipe 22.3 drew only view 0 of six here, validation-clean,
// so the graph tests carry the view mask and no pass uses it.)
TEST_F(RenderPassGpuTest, LayeredClearOfTwoCubesSixFaces) {
  render::Executor executor(ctx());
  const vk::Image c = target(ctx(), 6, 2, "c"), d = target(ctx(), 6, 2, "d");
  const vk::Pipeline pipeline = two_targets(ctx(), 0);
  graph::Graph g;
  auto hc = render::import_owned(g, "c", c, {}, render::kSampledInFragment, true);
  auto hd = render::import_owned(g, "d", d, {}, render::kSampledInFragment, true);
  {
    auto draw = g.add_pass("draw_face0", graph::QueueType::Graphics);
    hc = draw.write(hc, graph::Access::ColorAttachmentWrite, {0, 1, 0, 1});
    hd = draw.write(hd, graph::Access::ColorAttachmentWrite, {0, 1, 0, 1});
    draw.render_pass({.color = {{hc, graph::Load::Discard}, {hd, graph::Load::Discard}}});
    draw.execute([&](const graph::PassResources& r, VkCommandBuffer cmd) {
      r.begin_rendering(cmd);
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.pipeline);
      vkCmdDraw(cmd, 3, 1, 0, 0);
      vkCmdEndRendering(cmd);
    });
  }
  {
    auto clear = g.add_pass("clear_faces", graph::QueueType::Graphics);
    hc = clear.write(hc, graph::Access::ColorAttachmentWrite, {1, 1, 0, 6});
    hd = clear.write(hd, graph::Access::ColorAttachmentWrite, {1, 1, 0, 6});
    clear.render_pass({.color = {{hc, graph::Load::Clear, {{7.0f, -1.0f, 0.25f, 3.0f}}},
                                 {hd, graph::Load::Clear, {{-2.0f, 5.0f, 1.0f, 0.5f}}}}});
    clear.execute([](const graph::PassResources& r, VkCommandBuffer cmd) {
      r.begin_rendering(cmd);
      vkCmdEndRendering(cmd);
    });
  }
  const auto cg = g.compile();
  const auto& rp = *cg.passes[1].render_pass;
  EXPECT_EQ(rp.layers, 6u);
  EXPECT_EQ(rp.width, kSize / 2);
  render::run_once(ctx(), executor, g);
  expect_texels(read_back(ctx(), executor, c, 1), kSize / 2, 6, "cube c mip 1",
                [](uint32_t, uint32_t, uint32_t) { return std::array<float, 4>{7.0f, -1.0f, 0.25f, 3.0f}; });
  expect_texels(read_back(ctx(), executor, d, 1), kSize / 2, 6, "cube d mip 1",
                [](uint32_t, uint32_t, uint32_t) { return std::array<float, 4>{-2.0f, 5.0f, 1.0f, 0.5f}; });
  // Face 0 of mip 0 as the draw left it (the other faces hold nothing defined).
  const auto c0 = read_back(ctx(), executor, c, 0), d0 = read_back(ctx(), executor, d, 0);
  expect_texels(c0, kSize, 1, "cube c mip 0 face 0", [](uint32_t x, uint32_t y, uint32_t) { return expected(0, x, y, 0); });
  expect_texels(d0, kSize, 1, "cube d mip 0 face 0", [](uint32_t x, uint32_t y, uint32_t) { return expected(1, x, y, 0); });
}

} // namespace
} // namespace snell::test::render_pass
