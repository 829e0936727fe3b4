// The packed grid for the GPU (to_gpu). The shader itself is checked by reading
// its vertices back: tests/render/water_grid_gpu_test.cpp.
#include "tests/grid/grid_test_util.hpp"
#include "water/projected_grid.hpp"

#include <gtest/gtest.h>

namespace snell::test_grid {
namespace {

TEST(ProjectedGridGpu, InvisibleGridPacksZero) {
  const TestCamera cam = make_camera({0, 5, 0}, 90, 0, 60, 1.0, 0.1, 1000);
  const water::ProjectedGrid g = water::build_projected_grid(cam.view_proj, cam.eye, water::WaterVolume{});
  ASSERT_FALSE(g.visible);
  EXPECT_EQ(water::to_gpu(g, water::WaterVolume{}, cam.eye, {8, 8}).plane.y, 0.0f);
}

} // namespace
} // namespace snell::test_grid
