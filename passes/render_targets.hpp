#pragma once
// Dynamic-rendering begin with viewport and scissor: shared by the graphics passes.
#include <vulkan/vulkan.h>

namespace snell::passes {

struct ColorTarget { VkImageView view; VkAttachmentLoadOp load; VkClearColorValue clear; };
struct DepthTarget {
  VkImageView view = VK_NULL_HANDLE;
  VkAttachmentLoadOp load = VK_ATTACHMENT_LOAD_OP_CLEAR;
  float clear = 0.0f;
  VkAttachmentStoreOp store = VK_ATTACHMENT_STORE_OP_DONT_CARE;  // STORE when a later pass tests against it
  VkImageLayout layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;  // as the graph's access declares it
};
void begin_rendering(VkCommandBuffer cmd, uint32_t w, uint32_t h, const ColorTarget& color, const DepthTarget& depth = {});

} // namespace snell::passes
