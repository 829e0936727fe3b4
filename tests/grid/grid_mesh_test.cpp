// The projected grid as a mesh (water/grid_mesh.hpp): vertex counts from the
// viewport, and a triangle list checked by its topology (every cell covered by
// two triangles, every interior edge shared by exactly two), not by re-deriving
// the index formula.
#include "engine/core/error.hpp"
#include "water/grid_mesh.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <utility>

namespace snell::water {
namespace {

TEST(GridMesh, DimsFollowTheViewportAndSpacing) {
  // sqrt(2) / spacing vertices per pixel along each side (half of the grid on screen).
  EXPECT_EQ(grid_dims_for_viewport(1280, 720, 6.0), glm::ivec2(303, 171));
  EXPECT_EQ(grid_dims_for_viewport(1280, 720, 8.0), glm::ivec2(228, 129));
  EXPECT_EQ(grid_dims_for_viewport(1920, 1080, 6.0), glm::ivec2(454, 256));
  // Four times the pixels: about twice the vertices per side.
  auto small = grid_dims_for_viewport(640, 360, 4.0), big = grid_dims_for_viewport(1280, 720, 4.0);
  EXPECT_NEAR(double(big.x - 1) / (small.x - 1), 2.0, 0.02);
  EXPECT_NEAR(double(big.y - 1) / (small.y - 1), 2.0, 0.02);
  // Clamped to 16..kMaxGridSide per side.
  EXPECT_EQ(grid_dims_for_viewport(8, 8, 64.0), glm::ivec2(16, 16));
  EXPECT_EQ(grid_dims_for_viewport(16384, 16384, 1.0), glm::ivec2(kMaxGridSide, kMaxGridSide));
}

TEST(GridMesh, BadSpacingIsBadInput) {
  EXPECT_THROW(grid_dims_for_viewport(1280, 720, 0.0), Error);
  EXPECT_THROW(grid_dims_for_viewport(1280, 720, -1.0), Error);
  EXPECT_THROW(grid_dims_for_viewport(0, 720, 4.0), Error);
}

TEST(GridMesh, TrianglesTileTheGridWithSharedEdges) {
  const glm::ivec2 dims{7, 5};
  const auto idx = grid_triangle_indices(dims);
  ASSERT_EQ(idx.size(), size_t(6 * 4 * 6));
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  std::set<std::pair<int, int>> cells;
  for (size_t t = 0; t < idx.size(); t += 3) {
    int min_i = 1 << 30, min_j = 1 << 30, max_i = -1, max_j = -1;
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = idx[t + k], b = idx[t + (k + 1) % 3];
      ASSERT_LT(a, uint32_t(dims.x * dims.y));
      ASSERT_NE(a, b) << "degenerate triangle " << t / 3;
      edges[{std::min(a, b), std::max(a, b)}]++;
      const int i = int(a) % dims.x, j = int(a) / dims.x;
      min_i = std::min(min_i, i), max_i = std::max(max_i, i), min_j = std::min(min_j, j), max_j = std::max(max_j, j);
    }
    // Each triangle spans exactly one cell.
    ASSERT_EQ(max_i - min_i, 1);
    ASSERT_EQ(max_j - min_j, 1);
    cells.insert({min_i, min_j});
  }
  EXPECT_EQ(cells.size(), size_t((dims.x - 1) * (dims.y - 1)));
  // Boundary edges once, interior edges twice: a manifold sheet without holes.
  int boundary = 0;
  for (auto& [e, n] : edges) {
    ASSERT_LE(n, 2);
    boundary += n == 1;
  }
  EXPECT_EQ(boundary, 2 * (dims.x - 1) + 2 * (dims.y - 1));
}

TEST(GridMesh, TooSmallIsInternalError) { EXPECT_THROW(grid_triangle_indices({1, 5}), Error); }

} // namespace
} // namespace snell::water
