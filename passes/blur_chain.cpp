#include "passes/blur_chain.hpp"

#include <algorithm>
#include <bit>

#include <fmt/format.h>

namespace snell::passes {

using graph::Access;

uint32_t blur_chain_mips(uint32_t width, uint32_t height) {
  return uint32_t(std::bit_width(std::max({width, height, 1u})));
}

std::vector<graph::ImageHandle> add_blur_chain_mips(graph::Graph& g, std::vector<graph::ImageHandle> images,
                                                    uint32_t width, uint32_t height) {
  const uint32_t mips = blur_chain_mips(width, height);
  for (uint32_t m = 1; m < mips; ++m) {
    auto pass = g.add_pass(fmt::format("mip{}", m), graph::QueueType::Transfer);
    const graph::Subresource src{m - 1, 1, 0, 1}, dst{m, 1, 0, 1};
    for (const auto& image : images) pass.read(image, Access::TransferSrc, src);
    for (auto& image : images) image = pass.write(image, Access::TransferDst, dst);
    const int32_t sw = int32_t(std::max(width >> (m - 1), 1u)), sh = int32_t(std::max(height >> (m - 1), 1u));
    const int32_t dw = int32_t(std::max(width >> m, 1u)), dh = int32_t(std::max(height >> m, 1u));
    pass.execute([images, m, sw, sh, dw, dh](const graph::PassResources& r, VkCommandBuffer cmd) {
      VkImageBlit b{};
      b.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, m - 1, 0, 1};
      b.srcOffsets[1] = {sw, sh, 1};
      b.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, m, 0, 1};
      b.dstOffsets[1] = {dw, dh, 1};
      for (const auto& image : images) {
        const VkImage vi = r.image(image);
        vkCmdBlitImage(cmd, vi, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, vi, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &b,
                       VK_FILTER_LINEAR);
      }
    });
  }
  return images;
}

} // namespace snell::passes
