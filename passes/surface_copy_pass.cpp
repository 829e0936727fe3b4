#include "passes/surface_copy_pass.hpp"

namespace snell::passes {

using graph::Access;

SurfaceTexels create_surface_texels(graph::Graph& g, const std::string& prefix, uint32_t n) {
  const graph::BufferDesc desc{VkDeviceSize(n) * n * 16};
  return {g.create_buffer(prefix + "_displacement_texels", desc), g.create_buffer(prefix + "_normal_texels", desc)};
}

SurfaceImages add_surface_copy_pass(graph::Graph& g, const std::string& name, const SurfaceTexels& texels,
                                    SurfaceImages surface, uint32_t n) {
  auto copy = g.add_pass(name, graph::QueueType::Transfer);
  copy.read(texels.displacement, Access::TransferSrc);
  copy.read(texels.normal, Access::TransferSrc);
  surface.displacement = copy.write(surface.displacement, Access::TransferDst);
  surface.normal = copy.write(surface.normal, Access::TransferDst);
  copy.execute([texels, surface, n](const graph::PassResources& r, VkCommandBuffer cmd) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {n, n, 1};
    vkCmdCopyBufferToImage(cmd, r.buffer(texels.displacement), r.image(surface.displacement),
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    vkCmdCopyBufferToImage(cmd, r.buffer(texels.normal), r.image(surface.normal), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           1, &region);
  });
  return surface;
}

} // namespace snell::passes
