#include "engine/render/timed_submissions.hpp"

#include <chrono>

#include "engine/vk/check.hpp"

namespace snell::render {

TimedSubmissions::TimedSubmissions(const vk::Context& ctx, uint32_t count) : ctx_(ctx), cmds_(count) {
  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = ctx.queue_family();
  VkCommandPool pool;
  SNELL_VK(vkCreateCommandPool(ctx.device(), &pci, nullptr, &pool));
  pool_ = vk::UniqueCommandPool(ctx.device(), pool);
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = pool_;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = count;
  SNELL_VK(vkAllocateCommandBuffers(ctx.device(), &ai, cmds_.data()));
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence f;
  SNELL_VK(vkCreateFence(ctx.device(), &fci, nullptr, &f));
  fence_ = vk::UniqueFence(ctx.device(), f);
}

void TimedSubmissions::record(uint32_t i, const std::function<void(VkCommandBuffer)>& body) {
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  SNELL_VK(vkBeginCommandBuffer(cmds_.at(i), &bi));  // resets it (the pool allows that)
  body(cmds_[i]);
  SNELL_VK(vkEndCommandBuffer(cmds_[i]));
}

double TimedSubmissions::submit(uint32_t i) {
  VkFence f = fence_;
  SNELL_VK(vkResetFences(ctx_.device(), 1, &f));
  VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cbi.commandBuffer = cmds_.at(i);
  VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  si.commandBufferInfoCount = 1;
  si.pCommandBufferInfos = &cbi;
  const auto t0 = std::chrono::steady_clock::now();
  SNELL_VK(vkQueueSubmit2(ctx_.queue(), 1, &si, f));
  SNELL_VK(vkWaitForFences(ctx_.device(), 1, &f, VK_TRUE, UINT64_MAX));
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace snell::render
