#include "passes/background_pass.hpp"
#include "passes/render_targets.hpp"

#include <cstdint>
#include "shaders/background.frag.spv.h"
#include "shaders/fullscreen.vert.spv.h"

namespace snell::passes {

using graph::Access;

BackgroundPass::BackgroundPass(const vk::Context& ctx)
    : pipeline_([&] {
        vk::GraphicsPipelineDesc d;
        d.vertex_spirv = snell_spv_fullscreen_vert;
        d.fragment_spirv = snell_spv_background_frag;
        d.bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},
                      {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}};
        d.color_formats = {kHdrFormat};
        return vk::make_graphics_pipeline(ctx, "background", d);
      }()),
      ctx_(ctx) {}

graph::ImageHandle BackgroundPass::add(graph::Graph& g, const SceneInputs& in) const {
  auto hdr = g.create_image("hdr_radiance", {kHdrFormat, in.width, in.height});
  auto pass = g.add_pass("background", graph::QueueType::Graphics);
  pass.read(in.uniforms, Access::UniformBufferRead);
  pass.read(in.environment, Access::SampledFragment);
  hdr = pass.write(hdr, Access::ColorAttachmentWrite);
  pass.execute([this, in, hdr](const graph::PassResources& r, VkCommandBuffer cmd) {
    begin_rendering(cmd, in.width, in.height, {r.view(hdr), VK_ATTACHMENT_LOAD_OP_CLEAR, {}});
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.pipeline);
    vk::PushDescriptors()
        .uniform_buffer(0, r.buffer(in.uniforms))
        .sampled(1, r.view(in.environment), in.linear_clamp)
        .push(ctx_, cmd, pipeline_);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);
  });
  return hdr;
}

} // namespace snell::passes
