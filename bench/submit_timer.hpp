#pragma once
// SubmitTimer: one reusable command buffer, recorded once with a GPU timestamp
// pair around the work, then submitted many times; each run() returns the
// wall-clock time from vkQueueSubmit2 to the fence and the GPU timestamp interval.
#include "engine/vk/context.hpp"

#include <functional>

namespace snell::bench {

struct RunTime {
  double wall_ms = 0;
  double gpu_ms = 0;  // 0 if the device has no timestamps
};

class SubmitTimer {
public:
  explicit SubmitTimer(const vk::Context& ctx);
  ~SubmitTimer();
  SubmitTimer(const SubmitTimer&) = delete;
  SubmitTimer& operator=(const SubmitTimer&) = delete;
  void record(const std::function<void(VkCommandBuffer)>& work);
  RunTime run();
  VkCommandPool pool() const { return pool_; }
  VkFence fence() const { return fence_; }

private:
  const vk::Context& ctx_;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  VkQueryPool queries_ = VK_NULL_HANDLE;
};

// Median of `runs` run()s after `warmup` unmeasured ones (wall and GPU medians taken separately).
RunTime median_time(SubmitTimer& t, int warmup, int runs);

} // namespace snell::bench
