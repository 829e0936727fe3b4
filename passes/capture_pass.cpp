#include "passes/capture_pass.hpp"

namespace snell::passes {

using graph::Access;

namespace {

// A transfer pass copying mip 0, layer 0 of `image` (aspect) into `readback`.
graph::BufferHandle add_image_readback_pass(graph::Graph& g, const char* name, graph::ImageHandle image,
                                            VkImageAspectFlags aspect, graph::BufferHandle readback, uint32_t width,
                                            uint32_t height) {
  auto pass = g.add_pass(name, graph::QueueType::Transfer);
  pass.read(image, Access::TransferSrc);
  readback = pass.write(readback, Access::TransferDst);
  pass.execute([image, aspect, readback, width, height](const graph::PassResources& r, VkCommandBuffer cmd) {
    VkBufferImageCopy region{};
    region.imageSubresource = {aspect, 0, 0, 1};
    region.imageExtent = {width, height, 1};
    vkCmdCopyImageToBuffer(cmd, r.image(image), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.buffer(readback), 1, &region);
  });
  return readback;
}

} // namespace

graph::BufferHandle add_capture_pass(graph::Graph& g, graph::ImageHandle hdr, graph::BufferHandle readback,
                                     uint32_t width, uint32_t height) {
  return add_image_readback_pass(g, "capture", hdr, VK_IMAGE_ASPECT_COLOR_BIT, readback, width, height);
}

graph::BufferHandle add_depth_capture_pass(graph::Graph& g, graph::ImageHandle depth, graph::BufferHandle readback,
                                           uint32_t width, uint32_t height) {
  return add_image_readback_pass(g, "capture_depth", depth, VK_IMAGE_ASPECT_DEPTH_BIT, readback, width, height);
}

} // namespace snell::passes
