#pragma once
// The floor of snell-bench-frame at one size: the floor pass alone (its
// per-pass time, by the same method as the scenes' passes) and the floor frame
// (six floor passes in one submission, wall clock), medians.
#include "engine/render/frame_submit.hpp"

namespace snell::bench {

struct FloorTimes {
  double pass_ms = 0;   // one floor pass
  double frame_ms = 0;  // six of them, one submission
};

FloorTimes time_floor(const vk::Context& ctx, uint32_t width, uint32_t height, render::PassTimingMode mode,
                      int warmup, int frames);

} // namespace snell::bench
