// The analytic shapes against their geometry: area and enclosed volume from
// the triangles (divergence theorem) against the closed forms, outward
// counter-clockwise winding, unit normals, tangents along +u with glTF's
// bitangent sign, and the object transform's rotation order.
#include "engine/objects/mesh.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

namespace snell::objects {
namespace {
constexpr double kPi = std::numbers::pi;

struct Measures {
  double area = 0, volume = 0;
  double worst_winding = 1;  // min over triangles of dot(geometric normal, mean vertex normal)
};

Measures measure(const Mesh& m) {
  Measures out;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const glm::dvec3 a(m.vertices.at(m.indices[t]).position), b(m.vertices.at(m.indices[t + 1]).position),
        c(m.vertices.at(m.indices[t + 2]).position);
    const glm::dvec3 cr = glm::cross(b - a, c - a);
    out.area += 0.5 * glm::length(cr);
    out.volume += glm::dot(a, glm::cross(b, c)) / 6.0;  // signed tetrahedron with the origin
    const glm::dvec3 n = glm::dvec3(m.vertices[m.indices[t]].normal) + glm::dvec3(m.vertices[m.indices[t + 1]].normal) +
                         glm::dvec3(m.vertices[m.indices[t + 2]].normal);
    if (glm::length(cr) > 0) out.worst_winding = std::min(out.worst_winding, glm::dot(glm::normalize(cr), glm::normalize(n)));
  }
  return out;
}

// Tangent frames: unit, orthogonal to the normal, along the direction in
// which u grows, and B = cross(N, T) * w pointing where v shrinks (glTF: the
// texture's +Y is up in the image, v = 0 at the top).
void expect_tangent_frames(const Mesh& m) {
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Vertex& a = m.vertices[m.indices[t]];
    const Vertex& b = m.vertices[m.indices[t + 1]];
    const Vertex& c = m.vertices[m.indices[t + 2]];
    const glm::dvec3 e1 = glm::dvec3(b.position - a.position), e2 = glm::dvec3(c.position - a.position);
    const glm::dvec2 d1 = glm::dvec2(b.uv - a.uv), d2 = glm::dvec2(c.uv - a.uv);
    const double det = d1.x * d2.y - d2.x * d1.y;
    if (std::abs(det) < 1e-12) continue;
    const glm::dvec3 dpdu = (e1 * d2.y - e2 * d1.y) / det, dpdv = (e2 * d1.x - e1 * d2.x) / det;
    const glm::dvec3 n(a.normal), tan(a.tangent);
    ASSERT_NEAR(glm::length(n), 1.0, 1e-6);
    ASSERT_NEAR(glm::length(tan), 1.0, 1e-6);
    ASSERT_NEAR(glm::dot(n, tan), 0.0, 1e-6);
    EXPECT_GT(glm::dot(tan, glm::normalize(dpdu)), 0.5) << "tangent not along +u at triangle " << t / 3;
    const glm::dvec3 bit = glm::cross(n, tan) * double(a.tangent.w);
    EXPECT_LT(glm::dot(bit, glm::normalize(dpdv)), -0.5) << "bitangent not toward -v at triangle " << t / 3;
  }
}

TEST(Shapes, SphereMatchesItsClosedForms) {
  const double r = 0.7;
  const Mesh m = make_sphere(r, 96, 48);
  const Measures s = measure(m);
  // A polyhedron inscribed in the sphere: slightly less area and volume.
  EXPECT_NEAR(s.area / (4 * kPi * r * r), 1.0, 2e-3);
  EXPECT_NEAR(s.volume / (4.0 / 3.0 * kPi * r * r * r), 1.0, 3e-3);
  EXPECT_LT(s.area, 4 * kPi * r * r);
  EXPECT_GT(s.worst_winding, 0.99);
  for (const Vertex& v : m.vertices) {
    EXPECT_NEAR(glm::length(glm::dvec3(v.position)), r, 1e-6);
    EXPECT_NEAR(glm::dot(glm::dvec3(v.normal), glm::dvec3(v.position) / r), 1.0, 1e-6);
  }
  expect_tangent_frames(m);
  // The default tessellation the renderer uses is within 1%.
  EXPECT_NEAR(measure(make_sphere(r)).area / (4 * kPi * r * r), 1.0, 1e-2);
}

TEST(Shapes, BoxMatchesItsClosedForms) {
  const glm::dvec3 size(1.0, 2.5, 0.3);
  const Mesh m = make_box(size);
  const Measures s = measure(m);
  EXPECT_NEAR(s.area, 2 * (size.x * size.y + size.y * size.z + size.z * size.x), 1e-5);
  EXPECT_NEAR(s.volume, size.x * size.y * size.z, 1e-6);
  EXPECT_GT(s.worst_winding, 0.999);
  for (const Vertex& v : m.vertices)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::abs(v.position[k]), size[k] / 2, 1e-6);
  expect_tangent_frames(m);
}

TEST(Shapes, PlaneFacesUpWithItsSize) {
  const Mesh m = make_plane({4.0, 1.5});
  const Measures s = measure(m);
  EXPECT_NEAR(s.area, 6.0, 1e-6);
  EXPECT_GT(s.worst_winding, 0.999);
  for (const Vertex& v : m.vertices) {
    EXPECT_EQ(v.position.y, 0.0f);
    EXPECT_EQ(glm::dvec3(v.normal), glm::dvec3(0, 1, 0));
    EXPECT_NEAR(std::abs(v.position.x), 2.0, 1e-6);
    EXPECT_NEAR(std::abs(v.position.z), 0.75, 1e-6);
  }
  expect_tangent_frames(m);
}

glm::dvec3 apply(const glm::dmat4& m, const glm::dvec3& p) { return glm::dvec3(m * glm::dvec4(p, 1.0)); }
void expect_near(const glm::dvec3& a, const glm::dvec3& b) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 1e-12) << k;
}

TEST(ObjectTransform, RotatesAboutTheWorldAxesXThenYThenZ) {
  // Right-handed, counter-clockwise seen from the axis' positive end:
  // +90 about x takes +Y to +Z; about y, +Z to +X; about z, +X to +Y.
  expect_near(apply(object_to_world({}, {90, 0, 0}), {0, 1, 0}), {0, 0, 1});
  expect_near(apply(object_to_world({}, {0, 90, 0}), {0, 0, 1}), {1, 0, 0});
  expect_near(apply(object_to_world({}, {0, 0, 90}), {1, 0, 0}), {0, 1, 0});
  // The order: x first. +Y -(x 90)-> +Z -(y 90)-> +X; the other order gives +Y.
  expect_near(apply(object_to_world({}, {90, 90, 0}), {0, 1, 0}), {1, 0, 0});
  // x, then y, then z: +Y -> +Z -> +X -> +Y.
  expect_near(apply(object_to_world({}, {90, 90, 90}), {0, 1, 0}), {0, 1, 0});
  // +Z -(x 90)-> -Y -(y 90)-> -Y -(z 90)-> +X.
  expect_near(apply(object_to_world({}, {90, 90, 90}), {0, 0, 1}), {1, 0, 0});
  // Scale first, translation last.
  expect_near(apply(object_to_world({1, 2, 3}, {0, 90, 0}, 2.0), {0, 0, 1}), {3, 2, 3});
}

} // namespace
} // namespace snell::objects
