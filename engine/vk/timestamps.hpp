#pragma once
// GpuTimer: a timestamp query pool for N intervals, written with
// vkCmdWriteTimestamp2 around each recorded pass and read back after the
// frame's fence. Intervals are in milliseconds.
#include "engine/vk/context.hpp"
#include <vector>

namespace snell::vk {

class GpuTimer {
public:
  GpuTimer(const Context& ctx, uint32_t max_intervals);
  void reset(VkCommandBuffer cmd, uint32_t intervals);   // record before the first begin()
  void begin(VkCommandBuffer cmd, uint32_t interval);
  void end(VkCommandBuffer cmd, uint32_t interval);
  // Milliseconds per interval (0 where the device has no timestamps).
  std::vector<double> read(uint32_t intervals) const;
  bool available() const { return available_; }

private:
  const Context* ctx_;
  UniqueQueryPool pool_;
  uint32_t capacity_ = 0;
  bool available_ = false;
  uint64_t mask_ = ~0ull;
};

} // namespace snell::vk
