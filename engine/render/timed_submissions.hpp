#pragma once
// TimedSubmissions: command buffers recorded up front, then submitted one at a
// time and waited on, each timed by the wall clock from vkQueueSubmit2 to its
// fence: recording, allocation and fence creation stay out of the times. The
// profiling mode's per-pass submissions and the benchmarks' repeated
// submissions both use it. Command buffers may be re-recorded and resubmitted.
#include "engine/vk/context.hpp"

#include <functional>
#include <vector>

namespace snell::render {

class TimedSubmissions {
public:
  TimedSubmissions(const vk::Context& ctx, uint32_t count);
  TimedSubmissions(const TimedSubmissions&) = delete;
  TimedSubmissions& operator=(const TimedSubmissions&) = delete;

  void record(uint32_t i, const std::function<void(VkCommandBuffer)>& body);
  // Submits command buffer i and waits; returns the ms from submit to fence.
  double submit(uint32_t i);

  VkCommandPool pool() const { return pool_; }
  VkFence fence() const { return fence_; }

private:
  const vk::Context& ctx_;
  vk::UniqueCommandPool pool_;
  std::vector<VkCommandBuffer> cmds_;  // freed with pool_
  vk::UniqueFence fence_;
};

} // namespace snell::render
