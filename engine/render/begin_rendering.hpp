#pragma once
// vkCmdBeginRendering from a compiled render pass (engine/graph/render_pass.hpp):
// its attachments, their load and store ops and layouts as the graph derived
// them, then the viewport and scissor over the whole extent.
#include "engine/graph/render_pass.hpp"

#include <vulkan/vulkan.h>

#include <functional>

namespace snell::render {

// view(image, range): the view an attachment is rendered through.
using AttachmentViewFn = std::function<VkImageView(uint32_t image, const graph::Subresource& range)>;
void begin_rendering(VkCommandBuffer cmd, const graph::CompiledRenderPass& rp, const AttachmentViewFn& view);

} // namespace snell::render
