#include "bench/submit_timer.hpp"
#include "engine/core/median.hpp"
#include "engine/render/frame_submit.hpp"
#include "engine/vk/check.hpp"

#include <algorithm>
#include <chrono>
#include <vector>

namespace snell::bench {

SubmitTimer::SubmitTimer(const vk::Context& ctx) : ctx_(ctx) {
  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = ctx.queue_family();
  SNELL_VK(vkCreateCommandPool(ctx.device(), &pci, nullptr, &pool_));
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = pool_;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  SNELL_VK(vkAllocateCommandBuffers(ctx.device(), &ai, &cmd_));
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  SNELL_VK(vkCreateFence(ctx.device(), &fci, nullptr, &fence_));
  if (render::profiling_mode_for(ctx) == render::PassTimingMode::Timestamps) {
    VkQueryPoolCreateInfo qci{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qci.queryType = VK_QUERY_TYPE_TIMESTAMP;
    qci.queryCount = 2;
    SNELL_VK(vkCreateQueryPool(ctx.device(), &qci, nullptr, &queries_));
  }
}

SubmitTimer::~SubmitTimer() {
  vkDeviceWaitIdle(ctx_.device());
  if (queries_) vkDestroyQueryPool(ctx_.device(), queries_, nullptr);
  vkDestroyFence(ctx_.device(), fence_, nullptr);
  vkDestroyCommandPool(ctx_.device(), pool_, nullptr);
}

void SubmitTimer::record(const std::function<void(VkCommandBuffer)>& work) {
  SNELL_VK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  SNELL_VK(vkBeginCommandBuffer(cmd_, &bi));
  if (queries_) {
    vkCmdResetQueryPool(cmd_, queries_, 0, 2);
    vkCmdWriteTimestamp2(cmd_, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, queries_, 0);
  }
  work(cmd_);
  if (queries_) vkCmdWriteTimestamp2(cmd_, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, queries_, 1);
  SNELL_VK(vkEndCommandBuffer(cmd_));
}

RunTime SubmitTimer::run() {
  VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cbi.commandBuffer = cmd_;
  VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  si.commandBufferInfoCount = 1;
  si.pCommandBufferInfos = &cbi;
  SNELL_VK(vkResetFences(ctx_.device(), 1, &fence_));
  const auto t0 = std::chrono::steady_clock::now();
  SNELL_VK(vkQueueSubmit2(ctx_.queue(), 1, &si, fence_));
  SNELL_VK(vkWaitForFences(ctx_.device(), 1, &fence_, VK_TRUE, UINT64_MAX));
  const auto t1 = std::chrono::steady_clock::now();
  RunTime r;
  r.wall_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  if (queries_) {
    uint64_t ticks[2] = {0, 0};
    SNELL_VK(vkGetQueryPoolResults(ctx_.device(), queries_, 0, 2, sizeof(ticks), ticks, sizeof(uint64_t),
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    if (ticks[1] >= ticks[0]) r.gpu_ms = double(ticks[1] - ticks[0]) * ctx_.features().timestamp_period_ns * 1e-6;
  }
  return r;
}

RunTime median_time(SubmitTimer& t, int warmup, int runs) {
  for (int i = 0; i < warmup; ++i) t.run();
  std::vector<double> wall, gpu;
  for (int i = 0; i < runs; ++i) {
    auto r = t.run();
    wall.push_back(r.wall_ms);
    gpu.push_back(r.gpu_ms);
  }
  const bool timed = !gpu.empty() && gpu.front() >= 0;
  return {median(wall), timed ? median(gpu) : -1.0};
}

} // namespace snell::bench
