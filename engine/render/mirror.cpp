#include "engine/render/mirror.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace snell::render {
namespace {

double sign_or_one(double v) { return v < 0 ? -1.0 : 1.0; }

glm::dvec4 row(const glm::dmat4& m, int i) { return {m[0][i], m[1][i], m[2][i], m[3][i]}; }

void set_row(glm::dmat4& m, int i, const glm::dvec4& r) {
  for (int c = 0; c < 4; ++c) m[c][i] = r[c];
}

} // namespace

glm::dmat4 reflection_matrix(const Plane& p) {
  const glm::dvec3 n = p.normal;
  glm::dmat4 m(1.0);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] -= 2.0 * n[r] * n[c];
  m[3] = glm::dvec4(2.0 * p.offset * n, 1.0);
  return m;
}

std::optional<glm::dmat4> oblique_projection(const glm::dmat4& proj, const glm::dvec4& c) {
  // Clip space keeps 0 <= z <= w. With z's row replaced by w_row - a c, the
  // near condition w - z >= 0 becomes a (c . v) >= 0: the plane c. The far
  // condition z >= 0 becomes w_row . v >= a (c . v): choose a so that this
  // plane passes through the frustum's far corner Q furthest along c.
  const glm::dvec4 cc = glm::transpose(glm::inverse(proj)) * c;  // c in clip space
  const glm::dvec4 q_clip(sign_or_one(cc.x), sign_or_one(cc.y), 0.0, 1.0);
  glm::dvec4 q = glm::inverse(proj) * q_clip;
  if (q.w == 0.0) return std::nullopt;
  q /= q.w;
  const double cq = glm::dot(c, q);
  if (!(cq > 0.0)) return std::nullopt;  // the whole frustum is behind the plane
  const glm::dvec4 w_row = row(proj, 3);
  const double a = glm::dot(w_row, q) / cq;
  glm::dmat4 out = proj;
  set_row(out, 2, w_row - a * c);
  return out;
}

namespace {

// cam with its projection clipped obliquely at `keep` (in front kept), for its own view matrix.
std::optional<CameraMatrices> clip_at(CameraMatrices m, const Plane& keep) {
  // The plane in the camera's view space: planes transform by the inverse transpose.
  const glm::dvec4 world_plane(keep.normal, -keep.offset);
  const glm::dvec4 c = glm::transpose(glm::inverse(m.view)) * world_plane;
  if (!(c.w < 0.0)) return std::nullopt;  // the eye is on the kept side: an oblique near plane cannot hold it
  const auto proj = oblique_projection(m.proj, c);
  if (!proj) return std::nullopt;
  m.proj = *proj;
  m.view_proj = m.proj * m.view;
  return m;
}

} // namespace

std::optional<CameraMatrices> mirrored_camera(const CameraMatrices& cam, const Plane& mirror) {
  const glm::dmat4 r = reflection_matrix(mirror);
  CameraMatrices m = cam;
  m.view = cam.view * r;
  m.position = glm::dvec3(r * glm::dvec4(cam.position, 1.0));
  m.forward = glm::dvec3(r * glm::dvec4(cam.forward, 0.0));
  return clip_at(m, mirror);  // the mirrored eye is behind the mirror when the real one is in front
}

std::optional<CameraMatrices> clipped_camera(const CameraMatrices& cam, const Plane& keep) { return clip_at(cam, keep); }

} // namespace snell::render
