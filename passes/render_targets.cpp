#include "passes/render_targets.hpp"

namespace snell::passes {

graph::ImageHandle create_scene_depth(graph::Graph& g, const ViewInputs& view, VkSampleCountFlagBits samples) {
  return g.create_image("scene_depth", {kSceneDepthFormat, view.width, view.height, 1, 1, samples});
}

graph::ImageHandle add_depth_clear(graph::Graph& g, const ViewInputs& view, graph::ImageHandle depth) {
  auto pass = g.add_pass("depth_clear", graph::QueueType::Graphics);
  depth = pass.write(depth, graph::Access::DepthStencilWrite);
  const uint32_t w = view.width, h = view.height;
  pass.execute([depth, w, h](const graph::PassResources& r, VkCommandBuffer cmd) {
    begin_rendering(cmd, w, h, {VK_NULL_HANDLE, VK_ATTACHMENT_LOAD_OP_DONT_CARE, {}},
                    {r.view(depth), VK_ATTACHMENT_LOAD_OP_CLEAR, 0.0f, r.attachment_use(depth).store()});
    vkCmdEndRendering(cmd);
  });
  return depth;
}

void begin_rendering(VkCommandBuffer cmd, uint32_t w, uint32_t h, const ColorTarget& color, const DepthTarget& depth) {
  VkRenderingAttachmentInfo ca{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  ca.imageView = color.view;
  ca.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  ca.loadOp = color.load;
  ca.storeOp = color.store;
  if (color.resolve) {
    ca.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;  // float colour: the mean of the samples
    ca.resolveImageView = color.resolve;
    ca.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  }
  ca.clearValue.color = color.clear;
  VkRenderingAttachmentInfo da{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  da.imageView = depth.view;
  da.imageLayout = depth.layout;
  da.loadOp = depth.load;
  da.storeOp = depth.store;
  da.clearValue.depthStencil = {depth.clear, 0};
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, {w, h}};
  ri.layerCount = 1;
  ri.colorAttachmentCount = color.view ? 1 : 0;
  ri.pColorAttachments = color.view ? &ca : nullptr;
  ri.pDepthAttachment = depth.view ? &da : nullptr;
  ri.pStencilAttachment = depth.view && depth.stencil ? &da : nullptr;
  vkCmdBeginRendering(cmd, &ri);
  VkViewport vp{0, 0, float(w), float(h), 0, 1};
  VkRect2D sc{{0, 0}, {w, h}};
  vkCmdSetViewport(cmd, 0, 1, &vp);
  vkCmdSetScissor(cmd, 0, 1, &sc);
}

void set_front_face(VkCommandBuffer cmd, const ViewInputs& view) {
  vkCmdSetFrontFace(cmd, view.mirrored ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE);
}

void set_view_scissor(VkCommandBuffer cmd, const ViewInputs& view) {
  if (view.scissor) vkCmdSetScissor(cmd, 0, 1, &*view.scissor);
}

void begin_rendering_over(VkCommandBuffer cmd, const graph::PassResources& r, uint32_t w, uint32_t h,
                          graph::ImageHandle hdr, graph::ImageHandle depth, std::optional<graph::ImageHandle> resolved,
                          bool stencil) {
  const ColorTarget color{r.view(hdr), VK_ATTACHMENT_LOAD_OP_LOAD, {}, resolved ? r.view(*resolved) : VK_NULL_HANDLE,
                          resolved ? r.attachment_use(hdr).store() : VK_ATTACHMENT_STORE_OP_STORE};
  DepthTarget z{r.view(depth), VK_ATTACHMENT_LOAD_OP_LOAD, 0.0f, VK_ATTACHMENT_STORE_OP_NONE,
                VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL};
  z.stencil = stencil;
  begin_rendering(cmd, w, h, color, z);
}

} // namespace snell::passes
