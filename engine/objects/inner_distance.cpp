#include "engine/objects/inner_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>

namespace snell::objects {

std::vector<float> inner_distances(const Mesh& mesh, const glm::mat4& model, uint64_t budget) {
  const size_t nv = mesh.vertices.size(), nt = mesh.indices.size() / 3;
  std::vector<glm::dvec3> p(nv), n(nv);
  const glm::dmat3 nm = glm::inverseTranspose(glm::dmat3(model));
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (size_t i = 0; i < nv; ++i) {
    p[i] = glm::dvec3(glm::dmat4(model) * glm::dvec4(glm::dvec3(mesh.vertices[i].position), 1.0));
    const glm::dvec3 nn = nm * glm::dvec3(mesh.vertices[i].normal);
    n[i] = glm::length(nn) > 0 ? glm::normalize(nn) : glm::dvec3(0, 1, 0);
    lo = glm::min(lo, p[i]), hi = glm::max(hi, p[i]);
  }
  const double diameter = nv ? glm::length(hi - lo) : 0.0;
  std::vector<float> out(nv, float(diameter));
  if (uint64_t(nv) * nt > budget) return out;
  const double eps = 1e-7 * std::max(diameter, 1e-9);
  for (size_t i = 0; i < nv; ++i) {
    const glm::dvec3 o = p[i], d = -n[i];
    double best = std::numeric_limits<double>::infinity();
    for (size_t t = 0; t < nt; ++t) {
      const glm::dvec3 a = p[mesh.indices[3 * t]], b = p[mesh.indices[3 * t + 1]], c = p[mesh.indices[3 * t + 2]];
      const glm::dvec3 e1 = b - a, e2 = c - a, q = glm::cross(d, e2);
      const double det = glm::dot(e1, q);
      if (std::abs(det) < 1e-18) continue;
      const double inv = 1.0 / det;
      const glm::dvec3 s = o - a;
      const double u = glm::dot(s, q) * inv;
      constexpr double tol = 1e-9;  // a ray through a vertex or an edge still meets its triangles
      if (u < -tol || u > 1.0 + tol) continue;
      const glm::dvec3 r = glm::cross(s, e1);
      const double v = glm::dot(d, r) * inv;
      if (v < -tol || u + v > 1.0 + tol) continue;
      const double dist = glm::dot(e2, r) * inv;
      if (dist > 100.0 * eps && dist < best) best = dist;  // past the vertex's own triangles
    }
    if (std::isfinite(best)) out[i] = float(best);
  }
  return out;
}

} // namespace snell::objects
