#include "water/projected_grid.hpp"

#include "engine/core/error.hpp"
#include "water/constants.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <optional>
#include <vector>

namespace snell::water {
namespace {

constexpr glm::dvec3 kUp{0.0, 1.0, 0.0};

bool finite(double x) { return std::isfinite(x); }
bool finite(const glm::dvec3& v) { return finite(v.x) && finite(v.y) && finite(v.z); }
bool finite(const glm::dvec4& v) { return finite(glm::dvec3(v)) && finite(v.w); }
bool finite(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    if (!finite(m[c])) return false;
  return true;
}

// Homogeneous point -> Euclidean, if it is a finite point (not at/through infinity).
std::optional<glm::dvec3> dehomogenise(const glm::dvec4& p) {
  const double scale = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  if (!(std::abs(p.w) > 1e-12 * scale) || !finite(p)) return std::nullopt;
  return glm::dvec3(p) / p.w;
}

struct Frustum {
  std::array<glm::dvec3, 8> corners;  // index bits: 0 -> x = +1, 1 -> y = +1, 2 -> far
  glm::dvec3 forward, right;
};

// Unprojects clip (x, y, z); pulls z from `z_far` towards `z_near` when the
// point is at infinity (infinite far plane) or past it.
std::optional<glm::dvec3> corner(const glm::dmat4& inv, double x, double y, double z_far, double z_near,
                                 double near_w_sign) {
  for (double s : {0.0, 1e-9, 1e-6, 1e-3, 1e-1}) {
    const double z = z_far + (z_near - z_far) * s;
    const glm::dvec4 p = inv * glm::dvec4(x, y, z, 1.0);
    if (p.w * near_w_sign <= 0) continue;
    if (auto e = dehomogenise(p)) return e;
  }
  return std::nullopt;
}

Frustum camera_frustum(const glm::dmat4& view_proj, const glm::dvec3& cam) {
  const glm::dmat4 inv = glm::inverse(view_proj);
  if (!finite(inv)) bad_input("projected_grid: camera view_proj is singular or not finite");
  // Which end of the clip depth range [0,1] is the near plane?
  const glm::dvec4 c0 = inv * glm::dvec4(0, 0, 0, 1), c1 = inv * glm::dvec4(0, 0, 1, 1);
  const auto e0 = dehomogenise(c0), e1 = dehomogenise(c1);
  double z_near = 1, z_far = 0;  // reversed Z (Vulkan, snell's camera)
  if (e0 && e1) {
    if (glm::length(*e0 - cam) < glm::length(*e1 - cam)) std::swap(z_near, z_far);
  } else if (e0 && !e1) {
    std::swap(z_near, z_far);
  } else if (!e0 && !e1) {
    bad_input("projected_grid: camera view_proj has no finite near plane");
  }
  const double near_w = (z_near == 0 ? c0 : c1).w;
  const double w_sign = near_w > 0 ? 1.0 : -1.0;
  Frustum f;
  for (int i = 0; i < 8; ++i) {
    const double x = (i & 1) ? 1.0 : -1.0, y = (i & 2) ? 1.0 : -1.0;
    const auto p = (i & 4) ? corner(inv, x, y, z_far, z_near, w_sign) : corner(inv, x, y, z_near, z_near, w_sign);
    if (!p) bad_input("projected_grid: camera view_proj corner ({}, {}) cannot be unprojected", x, y);
    f.corners[i] = *p;
  }
  const glm::dvec3 near_c = (f.corners[0] + f.corners[1] + f.corners[2] + f.corners[3]) * 0.25;
  const glm::dvec3 far_c = (f.corners[4] + f.corners[5] + f.corners[6] + f.corners[7]) * 0.25;
  f.forward = glm::normalize(far_c - near_c);
  f.right = glm::normalize((f.corners[1] + f.corners[3]) - (f.corners[0] + f.corners[2]));
  if (!finite(f.forward) || !finite(f.right)) bad_input("projected_grid: camera frustum is degenerate");
  return f;
}

// Frustum ∩ slab [lo, hi]: corners inside + crossings of the 12 edges with the two planes.
std::vector<glm::dvec3> slab_points(const Frustum& f, double lo, double hi) {
  std::vector<glm::dvec3> pts;
  for (const auto& c : f.corners)
    if (c.y >= lo && c.y <= hi) pts.push_back(c);
  for (int i = 0; i < 8; ++i) {
    for (int bit : {1, 2, 4}) {
      const int j = i | bit;
      if (j == i) continue;  // each edge once: from the corner with the bit clear
      const glm::dvec3 a = f.corners[i], b = f.corners[j];
      for (double plane : {lo, hi}) {
        const double da = a.y - plane, db = b.y - plane;
        if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
          const double t = da / (da - db);
          glm::dvec3 p = a + t * (b - a);
          p.y = plane;
          pts.push_back(p);
        }
      }
    }
  }
  return pts;
}

} // namespace

ProjectedGrid build_projected_grid(const glm::dmat4& camera_view_proj, const glm::dvec3& camera_pos,
                                   const WaterVolume& vol) {
  if (!finite(vol.height_m) || !finite(vol.up_m) || !finite(vol.down_m) || !finite(vol.horizontal_m) ||
      vol.up_m < 0 || vol.down_m < 0 || vol.horizontal_m < 0)
    bad_input("projected_grid: WaterVolume fields must be finite and up/down/horizontal >= 0 "
              "(height_m={}, up_m={}, down_m={}, horizontal_m={})",
              vol.height_m, vol.up_m, vol.down_m, vol.horizontal_m);
  if (!finite(camera_view_proj) || !finite(camera_pos))
    bad_input("projected_grid: camera view_proj / position must be finite");

  ProjectedGrid g;
  const double h = vol.height_m, D = vol.horizontal_m;
  const Frustum fr = camera_frustum(camera_view_proj, camera_pos);
  const std::vector<glm::dvec3> slab = slab_points(fr, h - vol.down_m, h + vol.up_m);
  if (slab.empty()) return g;  // the frustum misses the water volume

  // Footprint on the base plane, expanded by +-D (square around the disc of radius D).
  std::vector<glm::dvec3> pts;
  pts.reserve(slab.size() * 5);
  for (const auto& p : slab) {
    pts.emplace_back(p.x, h, p.z);
    if (D > 0)
      for (auto [dx, dz] : {std::pair{D, D}, {D, -D}, {-D, D}, {-D, -D}}) pts.emplace_back(p.x + dx, h, p.z + dz);
  }

  // Projector position: mirrored under water, then kept above the upper plane.
  const bool under = camera_pos.y < h;
  glm::dvec3 P = camera_pos;
  glm::dvec3 fwd = fr.forward;
  if (under) {
    P.y = 2 * h - camera_pos.y;
    fwd.y = -fwd.y;
  }
  const double clearance = kProjectorClearance_m + kProjectorClearanceRel * (vol.up_m + vol.down_m);
  P.y = std::max(P.y, h + vol.up_m + clearance);
  const double Hp = P.y - h;

  // Heading (horizontal): from the camera's right vector (well defined looking
  // straight up/down), else its forward, else -Z.
  glm::dvec3 heading = glm::cross(kUp, fr.right);
  heading.y = 0;
  if (glm::length(heading) < 1e-6) heading = glm::dvec3(fwd.x, 0, fwd.z);
  if (glm::length(heading) < 1e-6) heading = glm::dvec3(0, 0, -1);
  heading = glm::normalize(heading);

  // Set the projector back along its heading until no footprint point sits
  // close beside it: a point at lateral offset l and depth d lands at projector
  // x = l / d, and one such point (typically the +-D expansion of the nearest
  // water, beside the camera) would otherwise stretch the range over the whole
  // grid and leave few vertices on screen.
  const glm::dvec3 side = glm::normalize(glm::cross(heading, kUp));
  double setback = 0;
  for (const auto& q : pts)
    setback = std::max(setback, std::abs(glm::dot(q - P, side)) / kMaxLateralSlope - glm::dot(q - P, heading));
  P -= heading * setback;

  const double beta_min = kMinProjectorDepressionDeg * kPi / 180.0;
  double beta = std::clamp(-std::asin(std::clamp(fwd.y, -1.0, 1.0)), beta_min, kPi / 2);
  // Every footprint point at depth >= kFrontMargin * Hp: depth(beta) = d cos(beta) + Hp sin(beta)
  // = R sin(beta + psi), psi = atan2(d, Hp); at beta = 90 deg depth = Hp, so a solution exists.
  for (const auto& q : pts) {
    const double d = glm::dot(q - P, heading);
    if (d * std::cos(beta) + Hp * std::sin(beta) >= kFrontMargin * Hp) continue;
    const double R = std::hypot(d, Hp), psi = std::atan2(d, Hp);
    beta = std::max(beta, std::asin(std::min(1.0, kFrontMargin * Hp / R)) - psi);
  }
  beta = std::min(beta, kPi / 2);
  const glm::dvec3 f = heading * std::cos(beta) - kUp * std::sin(beta);
  const glm::dvec3 up = heading * std::sin(beta) + kUp * std::cos(beta);

  const double n = Hp;  // near / far of the projector: any two depths work; keep them O(height)
  const glm::dmat4 view = glm::lookAtRH(P, P + f, up);
  const glm::dmat4 proj = glm::perspectiveRH_ZO(kPi / 2, 1.0, n, 2 * n);
  const glm::dmat4 vpp = proj * view;

  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY, wmax = 0;
  for (const auto& q : pts) {
    const glm::dvec4 c = vpp * glm::dvec4(q, 1.0);
    if (!(c.w > 0)) return g;  // cannot happen (depth >= margin); stay safe: draw nothing
    const double x = c.x / c.w, y = c.y / c.w;
    xmin = std::min(xmin, x), xmax = std::max(xmax, x);
    ymin = std::min(ymin, y), ymax = std::max(ymax, y);
    wmax = std::max(wmax, c.w);
  }
  // A footprint of zero width (e.g. a single crossing point) still needs an invertible range.
  const double min_extent = 1e-9 * std::max({1.0, std::abs(xmin), std::abs(xmax), std::abs(ymin), std::abs(ymax)});
  if (xmax - xmin < min_extent) xmin -= min_extent, xmax += min_extent;
  if (ymax - ymin < min_extent) ymin -= min_extent, ymax += min_extent;

  glm::dmat4 range(1.0);
  range[0][0] = xmax - xmin;
  range[1][1] = ymax - ymin;
  range[3][0] = xmin;
  range[3][1] = ymin;

  g.grid_to_world_ray = glm::inverse(vpp) * range;
  g.projector_view_proj = vpp;
  g.range = range;
  g.projector_pos = P;
  g.projector_depression_deg = beta * 180.0 / kPi;
  g.projector_setback_m = setback;
  g.ndc_range = {xmin, ymin, xmax, ymax};
  // Depth along the ray is n + t * n (near -> far is one unit of t); go 2x past the farthest point.
  g.max_ray_t = std::max(1.0, 2.0 * wmax / n);
  g.footprint_points = static_cast<int>(pts.size());
  g.visible = finite(g.grid_to_world_ray) && finite(vpp);
  if (!g.visible) g = ProjectedGrid{};
  return g;
}

bool grid_point_on_plane(const ProjectedGrid& g, double u, double v, double height_m, glm::dvec3& out) {
  const glm::dvec4 A = g.grid_to_world_ray * glm::dvec4(u, v, 0.0, 1.0);
  const glm::dvec4 B = g.grid_to_world_ray * glm::dvec4(u, v, 1.0, 1.0);
  if (!(A.w > 0) || !(B.w > 0)) return false;
  const glm::dvec3 a = glm::dvec3(A) / A.w, b = glm::dvec3(B) / B.w;
  const double descent = a.y - b.y;
  if (!(descent > 1e-12 * glm::length(b - a))) return false;  // horizontal or rising ray
  const double t = (a.y - height_m) / descent;
  if (!(t > -1.0)) return false;  // plane above the projector: hit behind it
  out = a + t * (b - a);
  out.y = height_m;
  return finite(out);
}

double on_screen_fraction(const ProjectedGrid& g, const glm::dmat4& camera_view_proj, double height_m, int n) {
  if (!g.visible || n < 2) return 0.0;
  int on = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      glm::dvec3 p;
      if (!grid_point_on_plane(g, double(i) / (n - 1), double(j) / (n - 1), height_m, p)) continue;
      const glm::dvec4 c = camera_view_proj * glm::dvec4(p, 1.0);
      if (c.w > 0 && std::abs(c.x) <= c.w && std::abs(c.y) <= c.w) ++on;
    }
  return double(on) / (double(n) * n);
}

gpu::ProjectedGrid to_gpu(const ProjectedGrid& g, const WaterVolume& vol, const glm::dvec3& origin,
                          glm::ivec2 grid_vertices) {
  gpu::ProjectedGrid out{};
  const glm::dmat4 rel = glm::translate(glm::dmat4(1.0), -origin) * g.grid_to_world_ray;
  out.grid_to_world_ray = glm::mat4(rel);
  out.plane = glm::vec4(float(vol.height_m - origin.y), g.visible ? 1.0f : 0.0f, 1e-6f, float(g.max_ray_t));
  out.origin = glm::vec4(glm::vec3(origin), 0.0f);
  out.dims = glm::ivec4(grid_vertices, 0, 0);
  return out;
}

} // namespace snell::water
