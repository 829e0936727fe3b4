#include "passes/glass_backdrop_pass.hpp"
#include "passes/background_pass.hpp"
#include "passes/render_targets.hpp"

#include "shaders/fullscreen.vert.spv.h"
#include "shaders/glass_backdrop.frag.spv.h"

namespace snell::passes {

using graph::Access;

GlassBackdropPass::GlassBackdropPass(const vk::Context& ctx)
    : pipeline_([&] {
        vk::GraphicsPipelineDesc d;
        d.vertex_spirv = snell_spv_fullscreen_vert;
        d.fragment_spirv = snell_spv_glass_backdrop_frag;
        const auto fs = VK_SHADER_STAGE_FRAGMENT_BIT;
        d.bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs}, {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs}};
        d.color_formats = {BackgroundPass::kHdrFormat};
        return vk::make_graphics_pipeline(ctx, "glass_backdrop", d);
      }()),
      nearest_(vk::make_sampler(ctx, "glass_backdrop nearest", VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE)),
      ctx_(ctx) {}

graph::ImageHandle GlassBackdropPass::add(graph::Graph& g, const ViewInputs& view, graph::ImageHandle hdr,
                                          graph::ImageHandle depth) const {
  auto backdrop = g.create_image("glass_backdrop", {BackgroundPass::kHdrFormat, view.width, view.height});
  auto pass = g.add_pass("glass_backdrop", graph::QueueType::Graphics);
  pass.read(hdr, Access::SampledFragment);
  pass.read(depth, Access::SampledFragment);
  backdrop = pass.write(backdrop, Access::ColorAttachmentWrite);
  pass.render_pass({.color = {{backdrop, graph::Load::Discard}}});  // the fullscreen triangle writes every pixel
  pass.execute([this, hdr, depth](const graph::PassResources& r, VkCommandBuffer cmd) {
    r.begin_rendering(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.pipeline);
    vk::PushDescriptors()
        .sampled(0, r.view(hdr), nearest_.get())
        .sampled(1, r.view(depth), nearest_.get())
        .push(ctx_, cmd, pipeline_);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);
  });
  return backdrop;
}

} // namespace snell::passes
