#include "passes/cube_face_copy_pass.hpp"

namespace snell::passes {

using graph::Access;

graph::ImageHandle add_cube_face_copy_pass(graph::Graph& g, graph::ImageHandle face_target, graph::ImageHandle cube,
                                           uint32_t face, uint32_t size) {
  auto pass = g.add_pass("copy", graph::QueueType::Transfer);
  pass.read(face_target, Access::TransferSrc);
  cube = pass.write(cube, Access::TransferDst, graph::Subresource{0, 1, face, 1});
  pass.execute([face_target, cube, face, size](const graph::PassResources& r, VkCommandBuffer cmd) {
    VkImageCopy region{};
    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, face, 1};
    region.extent = {size, size, 1};
    vkCmdCopyImage(cmd, r.image(face_target), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.image(cube),
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  });
  return cube;
}

} // namespace snell::passes
