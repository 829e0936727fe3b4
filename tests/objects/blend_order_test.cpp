// Draw orders: by distance (back_to_front: the opaque objects' front to back,
// reversed), and the blended objects' back to front by view depth, which
// differs where an object off to the side is farther from the eye but less
// deep along the view.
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

TEST(BlendOrder, BlendedObjectsGoByViewDepthNotDistance) {
  const glm::dvec3 eye(0, 1, -5), forward(0, 0, 1);
  // a: on the axis, 15 deep (and 15 away); b: 20 to the side, 7 deep but 21.2 away; c: 15 deep, 15.3 away.
  const std::vector<glm::dvec3> centres = {{0, 1, 10}, {20, 1, 2}, {-3, 1, 10}};
  EXPECT_EQ(back_to_front(centres, eye), (std::vector<size_t>{1, 2, 0}));  // by distance b is the farthest
  EXPECT_EQ(back_to_front_by_depth(centres, eye, forward), (std::vector<size_t>{0, 2, 1}));  // equal depths in scene order
  // Looking the other way the depths change sign, and so does the order.
  EXPECT_EQ(back_to_front_by_depth(centres, eye, -forward), (std::vector<size_t>{1, 0, 2}));
  // Along +X, b is the deepest.
  EXPECT_EQ(back_to_front_by_depth(centres, eye, {1, 0, 0}).front(), 1u);
  EXPECT_TRUE(back_to_front_by_depth({}, eye, forward).empty());
}

} // namespace
} // namespace snell::objects
