#include "engine/objects/mesh.hpp"

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

namespace snell::objects {
namespace {
constexpr double kPi = std::numbers::pi;

glm::vec3 f3(const glm::dvec3& v) { return glm::vec3(v); }
} // namespace

Mesh make_sphere(double radius, uint32_t slices, uint32_t stacks) {
  Mesh m;
  // (slices + 1) x (stacks + 1) vertices: the seam and the poles repeat, each with its own uv.
  for (uint32_t j = 0; j <= stacks; ++j) {
    const double v = double(j) / stacks, theta = v * kPi;  // from +Y down
    for (uint32_t i = 0; i <= slices; ++i) {
      const double u = double(i) / slices, phi = u * 2.0 * kPi;
      // phi = 0 on +Z, increasing toward +X (counter-clockwise seen from +Y).
      const glm::dvec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
      const glm::dvec3 t(std::cos(phi), 0.0, -std::sin(phi));  // d position / d u, unit
      m.vertices.push_back({f3(n * radius), f3(n), glm::vec2(float(u), float(v)), glm::vec4(f3(t), 1.0f)});
    }
  }
  for (uint32_t j = 0; j < stacks; ++j)
    for (uint32_t i = 0; i < slices; ++i) {
      const uint32_t a = j * (slices + 1) + i, b = a + slices + 1;
      // a (top left), b below it; counter-clockwise from outside.
      if (j != 0) m.indices.insert(m.indices.end(), {a, b, a + 1});
      if (j + 1 != stacks) m.indices.insert(m.indices.end(), {a + 1, b, b + 1});
    }
  return m;
}

Mesh make_box(const glm::dvec3& size) {
  Mesh m;
  const glm::dvec3 h = size * 0.5;
  // Each face: its normal, and two in-plane axes u, v with u x v = normal.
  const glm::dvec3 axes[6][3] = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                 {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                                 {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
  for (const auto& f : axes) {
    const glm::dvec3 n = f[0], u = f[1], v = f[2];
    const uint32_t base = uint32_t(m.vertices.size());
    for (int k = 0; k < 4; ++k) {
      const double su = (k == 1 || k == 2) ? 1.0 : -1.0, sv = k >= 2 ? 1.0 : -1.0;
      const glm::dvec3 p = (n + u * su + v * sv) * h;
      m.vertices.push_back({f3(p), f3(n), glm::vec2(float(0.5 + 0.5 * su), float(0.5 - 0.5 * sv)), glm::vec4(f3(u), 1.0f)});
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return m;
}

Mesh make_plane(const glm::dvec2& size) {
  Mesh m;
  const double hx = size.x * 0.5, hz = size.y * 0.5;
  // uv (0,0) at (-x, -z); u along +X, v along +Z.
  const glm::dvec2 c[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (const auto& k : c)
    m.vertices.push_back({glm::vec3(float(k.x * hx), 0.0f, float(k.y * hz)), glm::vec3(0, 1, 0),
                          glm::vec2(float(0.5 + 0.5 * k.x), float(0.5 + 0.5 * k.y)), glm::vec4(1, 0, 0, 1)});
  // Counter-clockwise seen from +Y: (-,-), (-,+), (+,+) ...
  m.indices = {0, 3, 2, 0, 2, 1};
  return m;
}

glm::dmat4 object_to_world(const glm::dvec3& position, const glm::dvec3& rotation_deg, double scale) {
  const glm::dmat4 I(1.0);
  const glm::dmat4 rx = glm::rotate(I, glm::radians(rotation_deg.x), glm::dvec3(1, 0, 0));
  const glm::dmat4 ry = glm::rotate(I, glm::radians(rotation_deg.y), glm::dvec3(0, 1, 0));
  const glm::dmat4 rz = glm::rotate(I, glm::radians(rotation_deg.z), glm::dvec3(0, 0, 1));
  return glm::translate(I, position) * rz * ry * rx * glm::scale(I, glm::dvec3(scale));
}

} // namespace snell::objects
