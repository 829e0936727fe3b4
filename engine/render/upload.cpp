#include "engine/render/upload.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/graph_import.hpp"

#include <algorithm>
#include <cstring>

namespace snell::render {

void run_once(const vk::Context& ctx, Executor& executor, graph::Graph& g) {
  auto compiled = g.compile();
  ctx.submit_and_wait([&](VkCommandBuffer cmd) { executor.record(g, compiled, cmd); });
}

void upload_image(const vk::Context& ctx, Executor& executor, const vk::Image& image, const void* data, size_t bytes,
                  const graph::ExternalState& final_state) {
  const auto* p = static_cast<const uint8_t*>(data);
  upload_image_levels(ctx, executor, image, {std::span<const uint8_t>(p, bytes)}, final_state);
}

void upload_image_levels(const vk::Context& ctx, Executor& executor, const vk::Image& image,
                         const std::vector<std::span<const uint8_t>>& levels, const graph::ExternalState& final_state) {
  size_t total = 0;
  for (const auto& l : levels) total += l.size();
  vk::Buffer staging(ctx, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::MemoryUse::Upload, "upload staging");
  std::vector<VkBufferImageCopy> regions;
  const auto& s = image.spec();
  size_t offset = 0;
  for (uint32_t k = 0; k < levels.size(); ++k) {
    std::memcpy(static_cast<uint8_t*>(staging.mapped()) + offset, levels[k].data(), levels[k].size());
    VkBufferImageCopy r{};
    r.bufferOffset = offset;
    r.imageSubresource = {vk::aspect_of(s.format), k, 0, s.layers};
    r.imageExtent = {std::max(1u, s.width >> k), std::max(1u, s.height >> k), 1};
    regions.push_back(r);
    offset += levels[k].size();
  }
  graph::Graph g;
  auto img = import_owned(g, "upload_target", image, {}, final_state, true);
  auto buf = import_owned(g, "upload_staging", staging, kHostWritten, {});
  auto pass = g.add_pass("upload", graph::QueueType::Transfer);
  pass.read(buf, graph::Access::TransferSrc);
  img = pass.write(img, graph::Access::TransferDst, {0, uint32_t(levels.size()), 0, graph::kAll});
  pass.execute([img, buf, regions](const graph::PassResources& r, VkCommandBuffer cmd) {
    vkCmdCopyBufferToImage(cmd, r.buffer(buf), r.image(img), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           uint32_t(regions.size()), regions.data());
  });
  run_once(ctx, executor, g);
}

} // namespace snell::render
