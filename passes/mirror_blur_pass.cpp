#include "passes/mirror_blur_pass.hpp"
#include "passes/blur_chain.hpp"
#include "passes/render_targets.hpp"

#include "shaders/fullscreen.vert.spv.h"
#include "shaders/mirror_blur_base.frag.spv.h"

namespace snell::passes {

using graph::Access;

MirrorBlurPass::MirrorBlurPass(const vk::Context& ctx)
    : pipeline_([&] {
        vk::GraphicsPipelineDesc d;
        d.vertex_spirv = snell_spv_fullscreen_vert;
        d.fragment_spirv = snell_spv_mirror_blur_base_frag;
        const auto fs = VK_SHADER_STAGE_FRAGMENT_BIT;
        d.bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                      {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fs},
                      {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, fs}};
        d.push_constant_bytes = sizeof(glm::vec4);
        d.color_formats = {kColorFormat, kDistanceFormat};
        return vk::make_graphics_pipeline(ctx, "mirror_blur_base", d);
      }()),
      nearest_(vk::make_sampler(ctx, "mirror_blur nearest", VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE)),
      ctx_(ctx) {}

MirrorBlurPass::Output MirrorBlurPass::add(graph::Graph& g, const ViewInputs& view, graph::ImageHandle color,
                                           graph::ImageHandle mask, const glm::vec4& plane) const {
  const uint32_t w = view.width, h = view.height, mips = blur_chain_mips(w, h);
  auto blur = g.create_image("view_blur", {kColorFormat, w, h, 1, mips});
  auto dist = g.create_image("view_distance", {kDistanceFormat, w, h, 1, mips});
  const graph::Subresource mip0{0, 1, 0, 1};
  auto pass = g.add_pass("blur_base", graph::QueueType::Graphics);
  pass.read(view.uniforms, Access::UniformBufferRead);
  pass.read(color, Access::SampledFragment);
  pass.read(mask, Access::SampledFragment);
  blur = pass.write(blur, Access::ColorAttachmentWrite, mip0);
  dist = pass.write(dist, Access::ColorAttachmentWrite, mip0);
  // Cleared: outside the mirror's bounds too the mips average what is there.
  pass.render_pass({.color = {{blur, graph::Load::Clear, {{0.0f, 0.0f, 0.0f, 0.0f}}},
                              {dist, graph::Load::Clear, {{0.0f, 0.0f, 0.0f, 0.0f}}}}});
  pass.execute([this, view, color, mask, plane](const graph::PassResources& r, VkCommandBuffer cmd) {
    r.begin_rendering(cmd);
    set_view_scissor(cmd, view);  // the mirror's bounds: the view is clear outside them
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.pipeline);
    vk::PushDescriptors()
        .sampled(0, r.view(color), nearest_.get())
        .sampled(1, r.view(mask), nearest_.get())
        .uniform_buffer(2, r.buffer(view.uniforms))
        .push(ctx_, cmd, pipeline_);
    vk::push_constants(cmd, pipeline_, plane);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);
  });
  const auto chained = add_blur_chain_mips(g, {blur, dist}, w, h);
  return {chained[0], chained[1]};
}

} // namespace snell::passes
