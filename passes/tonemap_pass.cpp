#include "passes/tonemap_pass.hpp"
#include "passes/render_targets.hpp"

#include <array>
#include <cstdint>
#include "shaders/fullscreen.vert.spv.h"
#include "shaders/tonemap.frag.spv.h"

namespace snell::passes {

bool is_srgb_format(VkFormat f) {
  switch (f) {
  case VK_FORMAT_R8G8B8A8_SRGB:
  case VK_FORMAT_B8G8R8A8_SRGB:
  case VK_FORMAT_A8B8G8R8_SRGB_PACK32:
    return true;
  default:
    return false;
  }
}

using graph::Access;

TonemapPass::TonemapPass(const vk::Context& ctx, VkFormat display_format)
    : pipeline_([&] {
        vk::GraphicsPipelineDesc d;
        d.vertex_spirv = snell_spv_fullscreen_vert;
        d.fragment_spirv = snell_spv_tonemap_frag;
        d.bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}};
        d.push_constant_bytes = 16;
        d.color_formats = {display_format};
        d.specialization = {is_srgb_format(display_format) ? 0u : 1u};
        return vk::make_graphics_pipeline(ctx, "tonemap", d);
      }()),
      ctx_(ctx) {}

graph::ImageHandle TonemapPass::add(graph::Graph& g, const SceneInputs& in, graph::ImageHandle hdr,
                                    graph::ImageHandle display, float exposure) const {
  auto pass = g.add_pass("tonemap", graph::QueueType::Graphics);
  pass.read(hdr, Access::SampledFragment);
  display = pass.write(display, Access::ColorAttachmentWrite);
  pass.render_pass({.color = {{display, graph::Load::Discard}}});  // the fullscreen triangle writes every pixel
  const std::array<float, 4> push{exposure, 0, 0, 0};
  pass.execute([this, in, hdr, push](const graph::PassResources& r, VkCommandBuffer cmd) {
    r.begin_rendering(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.pipeline);
    vk::PushDescriptors().sampled(0, r.view(hdr), in.linear_clamp).push(ctx_, cmd, pipeline_);
    vk::push_constants(cmd, pipeline_, push);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);
  });
  return display;
}

} // namespace snell::passes
