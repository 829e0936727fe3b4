// Blended objects draw back to front: farthest first, whatever the scene's order.
#include "engine/objects/blend_order.hpp"

#include <gtest/gtest.h>

namespace snell::objects {
namespace {

TEST(BlendOrder, FarthestFirstTiesInSceneOrder) {
  const glm::dvec3 eye(0, 1, -5);
  const std::vector<glm::dvec3> centres = {{0, 1, 0}, {0, 1, 10}, {3, 1, -5}, {0, 1, 3}, {-3, 1, -5}};
  // Distances: 5, 15, 3, 8, 3.
  EXPECT_EQ(back_to_front(centres, eye), (std::vector<size_t>{1, 3, 0, 2, 4}));
  // Seen from the other side the order turns round (ties still in scene order).
  EXPECT_EQ(back_to_front(centres, {0, 1, 20}), (std::vector<size_t>{2, 4, 0, 3, 1}));
  EXPECT_TRUE(back_to_front({}, eye).empty());
}

} // namespace
} // namespace snell::objects
