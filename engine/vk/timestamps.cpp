#include "engine/vk/timestamps.hpp"
#include "engine/vk/check.hpp"

namespace snell::vk {

GpuTimer::GpuTimer(const Context& ctx, uint32_t max_intervals) : ctx_(&ctx), capacity_(max_intervals) {
  available_ = ctx.features().timestamps && max_intervals > 0;
  if (!available_) return;
  VkQueryPoolCreateInfo ci{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  ci.queryType = VK_QUERY_TYPE_TIMESTAMP;
  ci.queryCount = 2 * max_intervals;
  VkQueryPool p;
  SNELL_VK(vkCreateQueryPool(ctx.device(), &ci, nullptr, &p));
  pool_ = UniqueQueryPool(ctx.device(), p);
  ctx.name(p, VK_OBJECT_TYPE_QUERY_POOL, "snell pass timestamps");
}

void GpuTimer::reset(VkCommandBuffer cmd, uint32_t intervals) {
  if (!available_) return;
  if (intervals > capacity_) fail(ErrorKind::Internal, "GpuTimer: {} intervals > capacity {}", intervals, capacity_);
  vkCmdResetQueryPool(cmd, pool_, 0, 2 * intervals);
}

void GpuTimer::begin(VkCommandBuffer cmd, uint32_t i) {
  if (available_) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, pool_, 2 * i);
}

void GpuTimer::end(VkCommandBuffer cmd, uint32_t i) {
  if (available_) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, pool_, 2 * i + 1);
}

std::vector<double> GpuTimer::read(uint32_t intervals) const {
  std::vector<double> ms(intervals, 0.0);
  if (!available_ || intervals == 0) return ms;
  std::vector<uint64_t> ticks(2 * intervals);
  SNELL_VK(vkGetQueryPoolResults(ctx_->device(), pool_, 0, 2 * intervals, ticks.size() * sizeof(uint64_t),
                                 ticks.data(), sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  const double ns = ctx_->features().timestamp_period_ns;
  for (uint32_t i = 0; i < intervals; ++i)
    ms[i] = ticks[2 * i + 1] >= ticks[2 * i] ? double(ticks[2 * i + 1] - ticks[2 * i]) * ns * 1e-6 : 0.0;
  return ms;
}

} // namespace snell::vk
