// d_N (engine/objects/inner_distance.cpp) against closed forms: through a
// sphere along the inward normal the distance is the diameter, 2r (the
// tessellation's chord is shorter by under 0.2% at 48 x 24); through a box
// from a face's vertex, the box's extent along that face's normal; a
// transform's scale scales it.
#include "engine/objects/inner_distance.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace snell::objects {
namespace {

TEST(InnerDistance, ThroughASphereIsItsDiameter) {
  const Mesh m = make_sphere(0.7);
  const auto d = inner_distances(m, glm::mat4(1.0f));
  ASSERT_EQ(d.size(), m.vertices.size());
  for (float v : d) EXPECT_NEAR(v, 1.4, 1.4 * 2e-3);
  const auto scaled = inner_distances(m, glm::mat4(glm::mat3(2.0f)));
  for (float v : scaled) EXPECT_NEAR(v, 2.8, 2.8 * 2e-3);
}

TEST(InnerDistance, ThroughABoxIsItsExtentAlongTheFaceNormal) {
  const glm::dvec3 size(0.4, 1.0, 2.5);
  const Mesh m = make_box(size);
  const auto d = inner_distances(m, glm::mat4(1.0f));
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    const glm::vec3 n = m.vertices[i].normal;
    const double want = std::abs(n.x) * size.x + std::abs(n.y) * size.y + std::abs(n.z) * size.z;
    EXPECT_NEAR(d[i], want, 1e-5) << i;
  }
}

TEST(InnerDistance, AnOpenMeshFallsBackToItsBoundingDiagonal) {
  const Mesh m = make_plane({2.0, 1.0});
  const auto d = inner_distances(m, glm::mat4(1.0f));
  for (float v : d) EXPECT_NEAR(v, std::sqrt(5.0), 1e-5);
}

} // namespace
} // namespace snell::objects
