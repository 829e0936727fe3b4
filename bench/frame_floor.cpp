#include "bench/frame_floor.hpp"
#include "engine/core/median.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/graph_import.hpp"
#include "passes/floor_pass.hpp"

#include <fmt/format.h>

#include <vector>

namespace snell::bench {
namespace {

// `count` floor passes, each into its own image, an output as a frame's
// targets are (so the graph stores it, as it stores what a later pass reads).
graph::Graph floor_graph(const passes::FloorPass& floor, const std::vector<vk::Image>& targets, int count) {
  graph::Graph g;
  for (int i = 0; i < count; ++i) {
    auto img = render::import_owned(g, fmt::format("floor_target_{}", i), targets.at(size_t(i)), {},
                                    render::kSampledInFragment, true);
    floor.add(g, img, fmt::format("floor_{}", i));
  }
  return g;
}

} // namespace

FloorTimes time_floor(const vk::Context& ctx, uint32_t width, uint32_t height, render::PassTimingMode mode,
                      int warmup, int frames) {
  passes::FloorPass floor(ctx);
  render::Executor executor(ctx);
  std::vector<vk::Image> targets;
  for (int i = 0; i < 6; ++i)
    targets.emplace_back(ctx, vk::ImageSpec{passes::FloorPass::kFormat, width, height, 1, 1, VK_SAMPLE_COUNT_1_BIT, false,
                                            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT},
                         fmt::format("floor_target_{}", i));
  auto one = floor_graph(floor, targets, 1);
  auto six = floor_graph(floor, targets, 6);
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
