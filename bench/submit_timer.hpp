#pragma once
// SubmitTimer: one reusable command buffer, recorded once with a GPU timestamp
// pair around the work, then submitted many times; each run() returns the
// wall-clock time from vkQueueSubmit2 to the fence and the GPU timestamp interval.
// On CPU drivers (lavapipe) no timestamps are recorded: they are clock reads at
// queue flush, not GPU times, and writing them cost ~0.2 ms per submission,
// which would inflate every small transform's wall clock.
#include "engine/vk/context.hpp"

#include <functional>

namespace snell::bench {

struct RunTime {
  double wall_ms = 0;
  double gpu_ms = -1;  // < 0: no real timestamps on this device (reported as null)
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
