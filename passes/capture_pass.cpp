#include "passes/capture_pass.hpp"

namespace snell::passes {

using graph::Access;

graph::BufferHandle add_capture_pass(graph::Graph& g, graph::ImageHandle hdr, graph::BufferHandle readback,
                                     uint32_t width, uint32_t height) {
  auto pass = g.add_pass("capture", graph::QueueType::Transfer);
  pass.read(hdr, Access::TransferSrc);
  readback = pass.write(readback, Access::TransferDst);
  pass.execute([hdr, readback, width, height](const graph::PassResources& r, VkCommandBuffer cmd) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {width, height, 1};
    vkCmdCopyImageToBuffer(cmd, r.image(hdr), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.buffer(readback), 1, &region);
  });
  return readback;
}

graph::BufferHandle add_depth_capture_pass(graph::Graph& g, graph::ImageHandle depth, graph::BufferHandle readback,
                                           uint32_t width, uint32_t height) {
  auto pass = g.add_pass("capture_depth", graph::QueueType::Transfer);
  pass.read(depth, Access::TransferSrc);
  readback = pass.write(readback, Access::TransferDst);
  pass.execute([depth, readback, width, height](const graph::PassResources& r, VkCommandBuffer cmd) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
    region.imageExtent = {width, height, 1};
    vkCmdCopyImageToBuffer(cmd, r.image(depth), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.buffer(readback), 1, &region);
  });
  return readback;
}

} // namespace snell::passes
