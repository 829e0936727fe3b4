// snell-bench-frame --compare (bench/frame_compare.hpp): rows are matched by
// scene, size and pass, and flagged when their floor ratio grew past the threshold.
#include "bench/frame_compare.hpp"

#include <gtest/gtest.h>

namespace snell::bench {
namespace {

nlohmann::json r(const std::string& scene, int w, const std::string& pass, double ratio) {
  return {{"scene", scene}, {"width", w}, {"height", w / 2}, {"pass", pass}, {"ms", ratio * 3}, {"floor_ratio", ratio}};
}

TEST(FrameCompare, FlagsOnlyRowsSlowerThanTheThreshold) {
  const nlohmann::json old = {r("default", 640, "water_surface", 2.0), r("default", 640, "frame", 1.0),
                              r("default", 1280, "frame", 1.0), r("gone", 640, "frame", 1.0)};
  const nlohmann::json now = {r("default", 640, "water_surface", 2.3),  // +15%: flagged
                              r("default", 640, "frame", 1.09),         // +9%: within 10%
                              r("default", 1280, "frame", 0.5),         // faster
                              r("new", 640, "frame", 9.0)};             // no old row: not compared
  const auto reg = find_regressions(old, now, 0.10);
  ASSERT_EQ(reg.size(), 1u);
  EXPECT_EQ(reg[0].key, "default 640x320 water_surface");
  EXPECT_DOUBLE_EQ(reg[0].old_ratio, 2.0);
  EXPECT_DOUBLE_EQ(reg[0].new_ratio, 2.3);
  EXPECT_EQ(find_regressions(old, now, 0.20).size(), 0u);
  EXPECT_EQ(find_regressions(now, now, 0.0).size(), 0u);
}

} // namespace
} // namespace snell::bench
