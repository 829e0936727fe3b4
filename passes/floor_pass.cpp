#include "passes/floor_pass.hpp"
#include "passes/render_targets.hpp"

#include <array>
#include <cstdint>
#include "shaders/floor.frag.spv.h"
#include "shaders/fullscreen.vert.spv.h"

namespace snell::passes {

FloorPass::FloorPass(const vk::Context& ctx, VkFormat format)
    : pipeline_([&] {
        vk::GraphicsPipelineDesc d;
        d.vertex_spirv = snell_spv_fullscreen_vert;
        d.fragment_spirv = snell_spv_floor_frag;
        d.push_constant_bytes = 16;
        d.color_formats = {format};
        return vk::make_graphics_pipeline(ctx, "floor", d);
      }()) {}

graph::ImageHandle FloorPass::add(graph::Graph& g, graph::ImageHandle target, const std::string& name) const {
  auto pass = g.add_pass(name, graph::QueueType::Graphics);
  target = pass.write(target, graph::Access::ColorAttachmentWrite);
  pass.render_pass({.color = {{target, graph::Load::Discard}}});  // the fullscreen triangle writes every pixel
  pass.execute([this](const graph::PassResources& r, VkCommandBuffer cmd) {
    r.begin_rendering(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.pipeline);
    vk::push_constants(cmd, pipeline_, std::array<float, 4>{0.999f, 1e-3f, 0.0f, 0.0f});
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);
  });
  return target;
}

} // namespace snell::passes
