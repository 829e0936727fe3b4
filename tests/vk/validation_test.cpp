// The validation harness itself: synchronization validation is really on (a
// missing barrier is reported), and the same work with the render graph's
// barriers is clean. Uses private contexts so the expected message does not
// fail the shared fixture.
#include "engine/graph/graph.hpp"
#include "engine/render/executor.hpp"
#include "engine/vk/memory.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <gtest/gtest.h>

namespace snell::test {
namespace {

using graph::Access;

// Clears an image with a transfer, then copies it into a buffer. With
// `graph_barriers` the graph orders them; without, the commands are recorded
// back to back with only the layout transitions, leaving a write-after-write
// and read-after-write hazard for synchronization validation to find.
size_t run(bool graph_barriers) {
  vk::ContextOptions o;
  o.validate = true;
  o.echo_validation = false;
  vk::Context ctx(o);
  vk::Image img(ctx, {VK_FORMAT_R32G32B32A32_SFLOAT, 16, 16, 1, 1, VK_SAMPLE_COUNT_1_BIT, false,
                      VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT}, "hazard image");
  vk::Buffer buf(ctx, 16 * 16 * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "hazard buffer");
  auto clear = [&](VkCommandBuffer cmd, VkImage i) {
    VkClearColorValue c{{1, 2, 3, 4}};
    VkImageSubresourceRange r{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cmd, i, VK_IMAGE_LAYOUT_GENERAL, &c, 1, &r);
  };
  auto copy = [&](VkCommandBuffer cmd, VkImage i, VkBuffer b) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {16, 16, 1};
    vkCmdCopyImageToBuffer(cmd, i, VK_IMAGE_LAYOUT_GENERAL, b, 1, &region);
  };
  if (graph_barriers) {
    graph::Graph g;
    auto gi = g.import_image("hazard image", {VK_FORMAT_R32G32B32A32_SFLOAT, 16, 16}, {}, {}, false);
    auto gb = g.import_buffer("hazard buffer", {16 * 16 * 16}, {},
                              {VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT}, true);
    auto p1 = g.add_pass("clear", graph::QueueType::Transfer);
    gi = p1.write(gi, Access::TransferDst);
    p1.execute([gi](const graph::PassResources& r, VkCommandBuffer cmd) {
      VkClearColorValue c{{1, 2, 3, 4}};
      VkImageSubresourceRange rg{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
      vkCmdClearColorImage(cmd, r.image(gi), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &c, 1, &rg);
    });
    auto p2 = g.add_pass("copy", graph::QueueType::Transfer);
    p2.read(gi, Access::TransferSrc);
    gb = p2.write(gb, Access::TransferDst);
    p2.execute([gi, gb](const graph::PassResources& r, VkCommandBuffer cmd) {
      VkBufferImageCopy region{};
      region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
      region.imageExtent = {16, 16, 1};
      vkCmdCopyImageToBuffer(cmd, r.image(gi), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.buffer(gb), 1, &region);
    });
    auto compiled = g.compile();
    render::Executor ex(ctx);
    ex.bind_image(gi, img.get(), img.spec());
    ex.bind_buffer(gb, buf.get());
    ctx.submit_and_wait([&](VkCommandBuffer cmd) { ex.record(g, compiled, cmd); });
  } else {
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
      b.dstStageMask = VK_PIPELINE_STAGE_2_CLEAR_BIT;
      b.dstAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
      b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
      b.newLayout = VK_IMAGE_LAYOUT_GENERAL;
      b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      b.image = img.get();
      b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
      VkDependencyInfo d{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
      d.imageMemoryBarrierCount = 1;
      d.pImageMemoryBarriers = &b;
      vkCmdPipelineBarrier2(cmd, &d);
      clear(cmd, img.get());
      copy(cmd, img.get(), buf.get());  // no barrier: read-after-write hazard
    });
  }
  return ctx.validation_message_count();
}

TEST(Validation, MissingBarrierIsReportedBySynchronizationValidation) { EXPECT_GE(run(false), 1u); }
TEST(Validation, GraphBarriersAreClean) { EXPECT_EQ(run(true), 0u); }

} // namespace
} // namespace snell::test
