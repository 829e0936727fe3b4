#include "passes/background_pass.hpp"
#include "shaders/shared/view.h"
#include "passes/render_targets.hpp"
#include "passes/water_surface_pass.hpp"

#include <cstdint>
#include <span>

#include <fmt/format.h>
#include "engine/core/error.hpp"
#include "shaders/background.frag.spv.h"
#include "shaders/background_multiview.frag.spv.h"
#include "shaders/fullscreen.vert.spv.h"

namespace snell::passes {

using graph::Access;

namespace {

vk::Pipeline make_pipeline(const vk::Context& ctx, bool behind, VkSampleCountFlagBits samples, bool multiview = false) {
  vk::GraphicsPipelineDesc d;
  d.vertex_spirv = snell_spv_fullscreen_vert;
  d.fragment_spirv = multiview ? std::span<const uint32_t>(snell_spv_background_multiview_frag)
                               : std::span<const uint32_t>(snell_spv_background_frag);
  d.view_mask = multiview ? 0x3fu : 0u;  // a dynamic cube's six faces
  d.bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},
                {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                {SNELL_VIEW_BINDING, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT}};
  d.color_formats = {BackgroundPass::kHdrFormat};
  if (behind) {
    // Reversed Z: depth cleared to 0 (far); the triangle at z = 0 passes only where nothing was drawn.
    d.depth_format = kSceneDepthFormat;
    d.depth_test = true;
    d.depth_write = false;
    d.depth_compare = VK_COMPARE_OP_GREATER_OR_EQUAL;
    d.samples = samples;  // behind the scene's (multisampled) geometry
  }
  return vk::make_graphics_pipeline(
      ctx, fmt::format("background{}{}", behind ? " (behind)" : "", multiview ? " (multiview)" : ""), d);
}

} // namespace

BackgroundPass::BackgroundPass(const vk::Context& ctx, VkSampleCountFlagBits samples, bool multiview)
    : pipeline_(make_pipeline(ctx, false, VK_SAMPLE_COUNT_1_BIT)),
      behind_pipeline_(make_pipeline(ctx, true, samples)),
      ctx_(ctx) {
  if (samples != VK_SAMPLE_COUNT_1_BIT) behind_single_ = make_pipeline(ctx, true, VK_SAMPLE_COUNT_1_BIT);
  if (multiview) {
    multiview_ = make_pipeline(ctx, false, VK_SAMPLE_COUNT_1_BIT, true);
    multiview_behind_ = make_pipeline(ctx, true, VK_SAMPLE_COUNT_1_BIT, true);
  }
}

const vk::Pipeline& BackgroundPass::multiview_pipeline(const ViewInputs& view, bool behind) const {
  const vk::Pipeline& p = behind ? multiview_behind_ : multiview_;
  if (view.view_mask != 0x3f || p.pipeline.get() == VK_NULL_HANDLE)
    fail(ErrorKind::Internal, "background: view mask {:#x}, built {}with the six-view pipelines", view.view_mask,
         p.pipeline.get() == VK_NULL_HANDLE ? "without " : "");
  return p;
}

graph::ImageHandle BackgroundPass::create_target(graph::Graph& g, const ViewInputs& view) {
  return g.create_image("hdr_radiance", {kHdrFormat, view.width, view.height});
}

graph::ImageHandle BackgroundPass::create_msaa_target(graph::Graph& g, const ViewInputs& view,
                                                      VkSampleCountFlagBits samples) {
  return g.create_image("hdr_radiance_msaa", {kHdrFormat, view.width, view.height, 1, 1, samples});
}

void BackgroundPass::draw(VkCommandBuffer cmd, const vk::Pipeline& p, const graph::PassResources& r,
                          const SceneInputs& in, const ViewInputs& view) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.pipeline);
  vk::PushDescriptors()
      .uniform_buffer(0, r.buffer(in.uniforms))
      .uniform_buffer(SNELL_VIEW_BINDING, r.buffer(view.uniforms))
      .sampled(1, r.view(in.environment), in.linear_clamp)
      .push(ctx_, cmd, p);
  vkCmdDraw(cmd, 3, 1, 0, 0);
  vkCmdEndRendering(cmd);
}

graph::ImageHandle BackgroundPass::add(graph::Graph& g, const SceneInputs& in, const ViewInputs& view,
                                       graph::ImageHandle hdr) const {
  auto pass = g.add_pass("background", graph::QueueType::Graphics);
  pass.read(in.uniforms, Access::UniformBufferRead);
  pass.read(view.uniforms, Access::UniformBufferRead);
  pass.read(in.environment, Access::SampledFragment);
  hdr = pass.write(hdr, Access::ColorAttachmentWrite);
  // The fullscreen triangle writes every pixel.
  pass.render_pass({.color = {{hdr, graph::Load::Discard}}, .view_mask = view.view_mask});
  const vk::Pipeline& pipeline = view.view_mask ? multiview_pipeline(view, false) : pipeline_;
  pass.execute([this, in, view, &pipeline](const graph::PassResources& r, VkCommandBuffer cmd) {
    r.begin_rendering(cmd);
    draw(cmd, pipeline, r, in, view);
  });
  return hdr;
}

graph::ImageHandle BackgroundPass::add_behind(graph::Graph& g, const SceneInputs& in, const ViewInputs& view,
                                              graph::ImageHandle hdr, graph::ImageHandle depth,
                                              std::optional<graph::ImageHandle> resolve_into) const {
  auto pass = g.add_pass("background", graph::QueueType::Graphics);
  pass.read(in.uniforms, Access::UniformBufferRead);
  pass.read(view.uniforms, Access::UniformBufferRead);
  pass.read(in.environment, Access::SampledFragment);
  pass.read(depth, Access::DepthStencilRead);
  hdr = pass.write(hdr, Access::ColorAttachmentReadWrite);
  std::optional<graph::ImageHandle> resolved;
  if (resolve_into) resolved = pass.write(*resolve_into, Access::ResolveWrite);
  const bool single = g.image_desc(hdr.index).samples == VK_SAMPLE_COUNT_1_BIT && behind_single_.pipeline.get() != VK_NULL_HANDLE;
  const vk::Pipeline& pipeline = view.view_mask ? multiview_pipeline(view, true) : single ? behind_single_ : behind_pipeline_;
  // Resolving: the samples are not stored when nothing reads them later.
  pass.render_pass({.color = {{.image = hdr, .resolve = resolved}},
                    .depth = graph::DepthAttachment{depth},
                    .view_mask = view.view_mask});
  pass.execute([this, in, view, &pipeline](const graph::PassResources& r, VkCommandBuffer cmd) {
    r.begin_rendering(cmd);
    draw(cmd, pipeline, r, in, view);
  });
  return resolved ? *resolved : hdr;
}

} // namespace snell::passes
