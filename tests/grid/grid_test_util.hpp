#pragma once
// Test helpers for the projected grid: an independent camera (lookAt RH +
// Vulkan reversed-Z perspective, y flipped), 2D convex hull and point-in-hull.
#include <algorithm>
#include <cmath>
#include <glm/ext/matrix_transform.hpp>
#include <glm/glm.hpp>
#include <vector>

namespace snell::test_grid {

struct TestCamera {
  glm::dvec3 eye{0.0};
  glm::dmat4 view_proj{1.0};
};

inline double radians(double deg) { return deg * 3.14159265358979323846 / 180.0; }

// pitch: + up; yaw: 0 -> looking along -Z, 90 -> along +X. Straight up/down uses up = -Z.
inline TestCamera make_camera(glm::dvec3 eye, double pitch_deg, double yaw_deg, double fov_y_deg, double aspect,
                              double znear, double zfar, bool infinite_far = false) {
  const double p = radians(pitch_deg), y = radians(yaw_deg);
  const glm::dvec3 dir(std::cos(p) * std::sin(y), std::sin(p), -std::cos(p) * std::cos(y));
  glm::dvec3 up(0, 1, 0);
  if (std::abs(std::abs(pitch_deg) - 90.0) < 1e-9) up = glm::dvec3(std::sin(y), 0, -std::cos(y));
  const glm::dmat4 view = glm::lookAtRH(eye, eye + dir, up);
  const double f = 1.0 / std::tan(radians(fov_y_deg) * 0.5);
  glm::dmat4 proj(0.0);
  proj[0][0] = f / aspect;
  proj[1][1] = -f;  // Vulkan: y down
  proj[2][3] = -1.0;
  if (infinite_far) {  // reversed Z, far at infinity: z_ndc = near / depth
    proj[2][2] = 0.0;
    proj[3][2] = znear;
  } else {  // reversed Z: near -> 1, far -> 0
    proj[2][2] = znear / (zfar - znear);
    proj[3][2] = znear * zfar / (zfar - znear);
  }
  return {eye, proj * view};
}

using P2 = glm::dvec2;

inline double cross2(P2 o, P2 a, P2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Andrew's monotone chain; counter-clockwise, no repeated last point.
inline std::vector<P2> convex_hull(std::vector<P2> pts) {
  std::sort(pts.begin(), pts.end(), [](P2 a, P2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<P2> h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross2(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}

// Signed distance of q outside a CCW convex polygon (<= 0 inside; max over edges).
inline double outside_distance(const std::vector<P2>& hull, P2 q) {
  double worst = -INFINITY;
  for (size_t i = 0; i < hull.size(); ++i) {
    const P2 a = hull[i], b = hull[(i + 1) % hull.size()];
    const P2 e = b - a;
    const double len = glm::length(e);
    if (len == 0) continue;
    worst = std::max(worst, -cross2(a, b, q) / len);
  }
  return worst;
}

} // namespace snell::test_grid
