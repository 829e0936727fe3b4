#include "engine/render/begin_rendering.hpp"

#include <vector>

namespace snell::render {
namespace {

VkRenderingAttachmentInfo info_of(const graph::CompiledAttachment& a, const AttachmentViewFn& view) {
  VkRenderingAttachmentInfo x{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  x.imageView = view(a.image, a.range);
  x.imageLayout = a.layout;
  x.loadOp = a.load;
  x.storeOp = a.store;
  x.clearValue = a.clear;
  if (a.resolve != UINT32_MAX) {
    x.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;  // float colour: the mean of the samples
    x.resolveImageView = view(a.resolve, a.resolve_range);
    x.resolveImageLayout = a.resolve_layout;
  }
  return x;
}

} // namespace

void begin_rendering(VkCommandBuffer cmd, const graph::CompiledRenderPass& rp, const AttachmentViewFn& view) {
  std::vector<VkRenderingAttachmentInfo> color;
  color.reserve(rp.color.size());
  for (const auto& c : rp.color) color.push_back(info_of(c, view));
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  if (rp.depth) depth = info_of(*rp.depth, view);
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, {rp.width, rp.height}};
  ri.layerCount = rp.layers;
  ri.viewMask = rp.view_mask;
  ri.colorAttachmentCount = uint32_t(color.size());
  ri.pColorAttachments = color.empty() ? nullptr : color.data();
  ri.pDepthAttachment = rp.depth ? &depth : nullptr;
  ri.pStencilAttachment = rp.depth && rp.depth->stencil ? &depth : nullptr;
  vkCmdBeginRendering(cmd, &ri);
  const VkViewport vp{0, 0, float(rp.width), float(rp.height), 0, 1};
  const VkRect2D sc{{0, 0}, {rp.width, rp.height}};
  vkCmdSetViewport(cmd, 0, 1, &vp);
  vkCmdSetScissor(cmd, 0, 1, &sc);
}

} // namespace snell::render
