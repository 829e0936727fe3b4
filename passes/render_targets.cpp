#include "passes/render_targets.hpp"

namespace snell::passes {

graph::ImageHandle create_scene_depth(graph::Graph& g, const ViewInputs& view, VkSampleCountFlagBits samples) {
  return g.create_image("scene_depth", {kSceneDepthFormat, view.width, view.height, 1, 1, samples});
}

graph::ImageHandle add_depth_clear(graph::Graph& g, graph::ImageHandle depth) {
  auto pass = g.add_pass("depth_clear", graph::QueueType::Graphics);
  depth = pass.write(depth, graph::Access::DepthStencilWrite);
  pass.render_pass({.depth = graph::DepthAttachment{depth, graph::Load::Clear}});
  pass.execute([](const graph::PassResources& r, VkCommandBuffer cmd) {
    r.begin_rendering(cmd);
    vkCmdEndRendering(cmd);
  });
  return depth;
}

void set_front_face(VkCommandBuffer cmd, const ViewInputs& view) {
  vkCmdSetFrontFace(cmd, view.mirrored ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE);
}

void set_view_scissor(VkCommandBuffer cmd, const ViewInputs& view) {
  if (view.scissor) vkCmdSetScissor(cmd, 0, 1, &*view.scissor);
}

} // namespace snell::passes
