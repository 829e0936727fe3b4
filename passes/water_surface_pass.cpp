#include "passes/water_surface_pass.hpp"
#include "passes/background_pass.hpp"
#include "passes/render_targets.hpp"

#include <cstdint>
#include "shaders/water_surface.frag.spv.h"
#include "shaders/water_surface.vert.spv.h"

namespace snell::passes {

using graph::Access;

WaterSurfacePass::WaterSurfacePass(const vk::Context& ctx)
    : pipeline_([&] {
        vk::GraphicsPipelineDesc d;
        d.vertex_spirv = snell_spv_water_surface_vert;
        d.fragment_spirv = snell_spv_water_surface_frag;
        const auto vf = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
        d.bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, vf},
                      {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                      {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_VERTEX_BIT},
                      {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}};
        d.color_formats = {BackgroundPass::kHdrFormat};
        d.depth_format = kDepthFormat;
        d.depth_test = true;
        d.depth_write = true;
        return vk::make_graphics_pipeline(ctx, "water_surface", d);
      }()),
      ctx_(ctx) {}

graph::ImageHandle WaterSurfacePass::add(graph::Graph& g, const SceneInputs& in, const SurfaceImages& surface,
                                         graph::ImageHandle hdr, glm::ivec2 grid) const {
  auto depth = g.create_image("scene_depth", {kDepthFormat, in.width, in.height});
  auto pass = g.add_pass("water_surface", graph::QueueType::Graphics);
  pass.read(in.uniforms, Access::UniformBufferRead);
  pass.read(in.environment, Access::SampledFragment);
  pass.read(surface.displacement, Access::SampledVertex);
  pass.read(surface.normal, Access::SampledFragment);
  hdr = pass.write(hdr, Access::ColorAttachmentReadWrite);
  depth = pass.write(depth, Access::DepthStencilWrite);
  const uint32_t vertices = uint32_t(grid.x - 1) * uint32_t(grid.y - 1) * 6;
  pass.execute([this, in, surface, hdr, depth, vertices](const graph::PassResources& r, VkCommandBuffer cmd) {
    begin_rendering(cmd, in.width, in.height, {r.view(hdr), VK_ATTACHMENT_LOAD_OP_LOAD, {}},
                    {r.view(depth), VK_ATTACHMENT_LOAD_OP_CLEAR, 0.0f});
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.pipeline);
    vk::PushDescriptors()
        .uniform_buffer(0, r.buffer(in.uniforms))
        .sampled(1, r.view(in.environment), in.linear_clamp)
        .sampled(2, r.view(surface.displacement), in.linear_clamp)
        .sampled(3, r.view(surface.normal), in.linear_clamp)
        .push(ctx_, cmd, pipeline_);
    vkCmdDraw(cmd, vertices, 1, 0, 0);
    vkCmdEndRendering(cmd);
  });
  return hdr;
}

} // namespace snell::passes
