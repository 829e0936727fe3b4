#pragma once
// SubmitTimer: one reusable command buffer, recorded once with a GPU timestamp
// pair around the work, then submitted many times; each run() returns the
// wall-clock time from vkQueueSubmit2 to the fence and the GPU timestamp interval.
// On CPU drivers (lavapipe) no timestamps are recorded: they are clock reads at
// queue flush, not GPU times, and writing them cost ~0.2 ms per submission,
// which would inflate every small transform's wall clock.
#include "engine/render/timed_submissions.hpp"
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
  void record(const std::function<void(VkCommandBuffer)>& work);
  RunTime run();
  VkCommandPool pool() const { return subs_.pool(); }
  VkFence fence() const { return subs_.fence(); }

private:
  const vk::Context& ctx_;
  render::TimedSubmissions subs_;  // one command buffer, resubmitted
  vk::UniqueQueryPool queries_;    // a timestamp pair where timestamps are real
};

// Median of `runs` run()s after `warmup` unmeasured ones (wall and GPU medians taken separately).
RunTime median_time(SubmitTimer& t, int warmup, int runs);

} // namespace snell::bench
