#include "bench/submit_timer.hpp"
#include "engine/core/median.hpp"
#include "engine/render/frame_submit.hpp"
#include "engine/vk/check.hpp"

#include <algorithm>
#include <vector>

namespace snell::bench {

SubmitTimer::SubmitTimer(const vk::Context& ctx) : ctx_(ctx), subs_(ctx, 1) {
  if (render::profiling_mode_for(ctx) == render::PassTimingMode::Timestamps) {
    VkQueryPoolCreateInfo qci{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qci.queryType = VK_QUERY_TYPE_TIMESTAMP;
    qci.queryCount = 2;
    VkQueryPool q;
    SNELL_VK(vkCreateQueryPool(ctx.device(), &qci, nullptr, &q));
    queries_ = vk::UniqueQueryPool(ctx.device(), q);
  }
}

void SubmitTimer::record(const std::function<void(VkCommandBuffer)>& work) {
  subs_.record(0, [&](VkCommandBuffer cmd) {
    if (queries_) {
      vkCmdResetQueryPool(cmd, queries_, 0, 2);
      vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, queries_, 0);
    }
    work(cmd);
    if (queries_) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, queries_, 1);
  });
}

RunTime SubmitTimer::run() {
  RunTime r;
  r.wall_ms = subs_.submit(0);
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
