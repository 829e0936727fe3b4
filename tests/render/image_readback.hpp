#pragma once
// Reads one mip of an image (every layer, layer after layer, rows top first)
// back to the host through a one-off graph: the image's bytes as stored.
// The image is sampled in fragment shaders before and after.
#include "engine/render/executor.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/graph_import.hpp"
#include "engine/render/upload.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace snell::test {

inline std::vector<uint8_t> read_mip(const vk::Context& ctx, render::Executor& executor, const vk::Image& image,
                                     uint32_t mip, uint32_t texel_bytes) {
  const auto& s = image.spec();
  const uint32_t w = std::max(1u, s.width >> mip), h = std::max(1u, s.height >> mip);
  const VkDeviceSize bytes = VkDeviceSize(w) * h * s.layers * texel_bytes;
  vk::Buffer rb(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "readback");
  graph::Graph g;
  const auto img = render::import_owned(g, "image", image, render::kSampledInFragment, render::kSampledInFragment);
  const auto buf = render::import_owned(g, "readback", rb, {}, render::kHostRead, true);
  auto pass = g.add_pass("readback", graph::QueueType::Transfer);
  pass.read(img, graph::Access::TransferSrc, {mip, 1, 0, graph::kAll});
  pass.write(buf, graph::Access::TransferDst);
  pass.execute([img, buf, w, h, mip, layers = s.layers](const graph::PassResources& r, VkCommandBuffer cmd) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, mip, 0, layers};
    region.imageExtent = {w, h, 1};
    vkCmdCopyImageToBuffer(cmd, r.image(img), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.buffer(buf), 1, &region);
  });
  render::run_once(ctx, executor, g);
  rb.invalidate();
  std::vector<uint8_t> out(bytes);
  std::memcpy(out.data(), rb.mapped(), out.size());
  return out;
}

} // namespace snell::test
