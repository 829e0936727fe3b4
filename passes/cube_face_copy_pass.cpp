#include "passes/cube_face_copy_pass.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace snell::passes {

using graph::Access;

graph::ImageHandle add_cube_face_copy_pass(graph::Graph& g, graph::ImageHandle face_target, graph::ImageHandle cube,
                                           uint32_t face, uint32_t size, uint32_t layers) {
  auto pass = g.add_pass("copy", graph::QueueType::Transfer);
  pass.read(face_target, Access::TransferSrc);
  cube = pass.write(cube, Access::TransferDst, graph::Subresource{0, 1, face, layers});
  pass.execute([face_target, cube, face, size, layers](const graph::PassResources& r, VkCommandBuffer cmd) {
    VkImageCopy region{};
    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, layers};
    region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, face, layers};
    region.extent = {size, size, 1};
    vkCmdCopyImage(cmd, r.image(face_target), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.image(cube),
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  });
  return cube;
}

graph::ImageHandle add_cube_mip_passes(graph::Graph& g, graph::ImageHandle cube, const std::vector<uint32_t>& faces,
                                       uint32_t size, uint32_t mips, VkFilter filter) {
  if (faces.empty()) return cube;
  for (uint32_t m = 1; m < mips; ++m) {
    auto pass = g.add_pass(fmt::format("mip{}", m), graph::QueueType::Transfer);
    for (uint32_t f : faces) pass.read(cube, Access::TransferSrc, graph::Subresource{m - 1, 1, f, 1});
    for (uint32_t f : faces) cube = pass.write(cube, Access::TransferDst, graph::Subresource{m, 1, f, 1});
    const int32_t src = int32_t(std::max(size >> (m - 1), 1u)), dst = int32_t(std::max(size >> m, 1u));
    pass.execute([cube, faces, m, src, dst, filter](const graph::PassResources& r, VkCommandBuffer cmd) {
      std::vector<VkImageBlit> regions;
      for (uint32_t f : faces) {
        VkImageBlit b{};
        b.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, m - 1, f, 1};
        b.srcOffsets[1] = {src, src, 1};
        b.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, m, f, 1};
        b.dstOffsets[1] = {dst, dst, 1};
        regions.push_back(b);
      }
      const VkImage image = r.image(cube);
      vkCmdBlitImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     uint32_t(regions.size()), regions.data(), filter);
    });
  }
  return cube;
}

} // namespace snell::passes
