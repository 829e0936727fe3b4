#include "bench/frame_floor.hpp"
#include "engine/core/median.hpp"
#include "passes/floor_pass.hpp"

#include <fmt/format.h>

namespace snell::bench {
namespace {

// `count` floor passes, each into its own transient image (kept by side_effect).
graph::Graph floor_graph(const passes::FloorPass& floor, uint32_t w, uint32_t h, int count) {
  graph::Graph g;
  for (int i = 0; i < count; ++i) {
    auto img = g.create_image(fmt::format("floor_target_{}", i), {passes::FloorPass::kFormat, w, h});
    floor.add(g, img, w, h, fmt::format("floor_{}", i));
    g.pass(g.pass_count() - 1).side_effect();
  }
  return g;
}

} // namespace

FloorTimes time_floor(const vk::Context& ctx, uint32_t width, uint32_t height, render::PassTimingMode mode,
                      int warmup, int frames) {
  passes::FloorPass floor(ctx);
  render::Executor executor(ctx);
  auto one = floor_graph(floor, width, height, 1);
  auto six = floor_graph(floor, width, height, 6);
  const auto one_c = one.compile(), six_c = six.compile();
  std::vector<double> pass_ms, frame_ms;
  for (int i = 0; i < warmup + frames; ++i) {
    auto a = render::submit_frame(ctx, executor, one, one_c, mode);
    auto b = render::submit_frame(ctx, executor, six, six_c, render::whole_frame_mode_for(ctx));
    if (i < warmup) continue;
    pass_ms.push_back(a.passes.at(0).gpu_ms);
    frame_ms.push_back(b.frame_ms);
  }
  return {median(pass_ms), median(frame_ms)};
}

} // namespace snell::bench
