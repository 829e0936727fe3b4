// Projected grid: robustness (no NaN/Inf), visibility, on-screen fraction and
// coverage of every visible water pixel (base plane and displaced volume),
// checked by independent ray casts from the camera through screen samples.
#include "tests/grid/grid_test_util.hpp"
#include "engine/core/error.hpp"
#include "water/projected_grid.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace snell::test_grid {
namespace {

using water::WaterVolume;

struct Case {
  const char* name;
  glm::dvec3 eye;
  double pitch_deg, yaw_deg, fov_y_deg;
  WaterVolume vol;
  bool visible;
  double min_fraction;  // required on-screen fraction (64 x 64 grid); < 0: not checked (plane not on screen)
  double znear = 0.1, zfar = 5000.0;
  bool infinite_far = false;
};

constexpr double kAspect = 16.0 / 9.0;
const WaterVolume kCalm{0.0, 0.25, 0.25, 0.25};     // typical small waves
const WaterVolume kRough{0.0, 1.0, 1.0, 1.0};       // the brief's default bounds, choppy
const WaterVolume kExtreme{0.0, 40.0, 40.0, 60.0};  // extreme displacement bounds
const WaterVolume kRaised{12.5, 0.5, 0.5, 0.3};     // base plane not at y = 0

// On-screen fraction of the base plane's grid vertices, required:
//  >= 0.5 for normal views: camera at least 4 x (up + horizontal) from the base plane;
//  >= 0.8 for a high camera (10 km), where the volume is negligible and the
//         projector is close to the camera (Johanson: ~1 near the horizon);
//  not checked (-1) where the camera is inside or close to the displacement
//  volume (water line, 1 mm, rough/extreme bounds at 2 m): the grid must reach
//  water only crests make visible, and the base plane is seen edge-on or not at
//  all, so few base-plane vertices are on screen by construction; the
//  projector's setback (kMaxLateralSlope) keeps 7-20% there instead of <1%.
//  Coverage is checked in every case.
const Case kCases[] = {
    {"horizon_2m", {0, 2, 0}, 0, 0, 60, kCalm, true, 0.5},
    {"horizon_2m_rough", {0, 2, 0}, 0, 0, 60, kRough, true, 0.12},
    {"horizon_infinite_far", {3, 2, -7}, 0, 30, 60, kCalm, true, 0.5, 0.1, 0.0, true},
    {"slightly_down", {0, 2, 0}, -10, 45, 60, kCalm, true, 0.5},
    {"down_45", {5, 20, 5}, -45, 200, 70, kRough, true, 0.5},
    {"straight_down", {0, 10, 0}, -90, 0, 60, kCalm, true, 0.5},
    {"straight_down_low_rough", {0, 3, 0}, -90, 30, 60, kRough, true, 0.2},
    {"straight_up_narrow", {0, 2, 0}, 90, 0, 60, kCalm, false, -1},
    {"up_30_narrow", {0, 2, 0}, 30, 0, 40, kCalm, false, -1},
    {"up_50_wide_sees_water", {0, 2, 0}, 50, 0, 120, kCalm, true, 0.5},
    {"straight_up_inside_volume", {0, 0.1, 0}, 90, 0, 60, kCalm, true, -1},
    {"water_line_horizon", {0, 0, 0}, 0, 0, 60, kCalm, true, 0.1},
    {"water_line_down", {0, 0, 0}, -30, 10, 60, kCalm, true, 0.15},
    {"water_line_up", {0, 0, 0}, 30, 10, 60, kCalm, true, -1},
    {"under_horizon", {0, -2, 0}, 0, 0, 60, kCalm, true, 0.5},
    {"under_looking_up", {0, -3, 0}, 60, 120, 60, kCalm, true, 0.5},
    {"under_straight_up", {0, -5, 0}, 90, 0, 60, kCalm, true, 0.5},
    {"under_looking_down", {0, -3, 0}, -60, 0, 60, kCalm, false, -1},
    {"height_10km_horizon", {100, 10000, 50}, 0, 0, 60, kRough, true, 0.8, 1.0, 200000.0},
    {"height_10km_down", {100, 10000, 50}, -60, 0, 60, kRough, true, 0.8, 1.0, 200000.0},
    {"height_1mm_horizon", {0, 0.001, 0}, 0, 0, 60, kCalm, true, 0.07, 0.001, 5000.0},
    {"height_1mm_flat", {0, 0.001, 0}, -5, 0, 60, WaterVolume{0, 0, 0, 0}, true, 0.5, 0.0005, 5000.0},
    {"extreme_bounds_low", {0, 2, 0}, -10, 0, 60, kExtreme, true, 0.08},
    {"extreme_bounds_high", {0, 500, 0}, -30, 0, 60, kExtreme, true, 0.5, 1.0, 50000.0},
    {"raised_plane_horizon", {0, 20, 0}, -2, 300, 75, kRaised, true, 0.5},
    {"raised_plane_low", {0, 14, 0}, -2, 300, 75, kRaised, true, -1},
};

bool finite(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

// Camera ray through NDC (x, y): segment from the near plane (z = 1) to the far plane (z = 0).
bool pixel_segment(const glm::dmat4& inv_vp, double x, double y, glm::dvec3& a, glm::dvec3& b) {
  const glm::dvec4 n = inv_vp * glm::dvec4(x, y, 1.0, 1.0);
  glm::dvec4 f = inv_vp * glm::dvec4(x, y, 0.0, 1.0);
  if (std::abs(f.w) < 1e-12 * glm::length(glm::dvec3(f))) f = inv_vp * glm::dvec4(x, y, 1e-6, 1.0);  // infinite far
  a = glm::dvec3(n) / n.w;
  b = glm::dvec3(f) / f.w;
  return true;
}

// Hit of the camera segment with y = level, if the segment crosses it.
bool hit_level(const glm::dvec3& a, const glm::dvec3& b, double level, glm::dvec3& out) {
  const double da = a.y - level, db = b.y - level;
  if (da == db || (da > 0) == (db > 0)) return da == 0 ? (out = a, true) : false;
  out = a + (da / (da - db)) * (b - a);
  return true;
}

class ProjectedGridCase : public ::testing::TestWithParam<Case> {};

TEST_P(ProjectedGridCase, CoversVisibleWater) {
  const Case& c = GetParam();
  const TestCamera cam = make_camera(c.eye, c.pitch_deg, c.yaw_deg, c.fov_y_deg, kAspect, c.znear, c.zfar,
                                     c.infinite_far);
  const water::ProjectedGrid g = water::build_projected_grid(cam.view_proj, cam.eye, c.vol);
  ASSERT_EQ(g.visible, c.visible) << c.name;
  ASSERT_TRUE(finite(g.grid_to_world_ray));
  ASSERT_TRUE(finite(g.projector_view_proj));
  const double h = c.vol.height_m;
  if (!g.visible) {
    EXPECT_EQ(water::on_screen_fraction(g, cam.view_proj, h, 8), 0.0);
    return;
  }
  // The projector is above the upper plane and looks below the horizon.
  EXPECT_GT(g.projector_pos.y, h + c.vol.up_m);
  EXPECT_GE(g.projector_depression_deg, water::kMinProjectorDepressionDeg - 1e-9);
  EXPECT_LE(g.projector_depression_deg, 90.0 + 1e-9);

  // Every grid vertex lands on the plane, finite.
  constexpr int kN = 64;
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      glm::dvec3 p;
      ASSERT_TRUE(water::grid_point_on_plane(g, i / double(kN - 1), j / double(kN - 1), h, p))
          << c.name << " u=" << i << " v=" << j;
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.z)) << c.name;
    }
  const double frac = water::on_screen_fraction(g, cam.view_proj, h, kN);
  std::printf("[ fraction ] %-28s %.4f (depression %.2f deg)\n", c.name, frac, g.projector_depression_deg);
  RecordProperty("on_screen_fraction", fmt::format("{:.4f}", frac));
  if (c.min_fraction >= 0) {
    EXPECT_GE(frac, c.min_fraction) << c.name;
  }

  // Footprint: convex hull of the projected border (x, z).
  std::vector<P2> border;
  constexpr int kB = 64;
  for (int k = 0; k <= kB; ++k) {
    const double s = k / double(kB);
    for (auto [u, v] : {std::pair{s, 0.0}, {s, 1.0}, {0.0, s}, {1.0, s}}) {
      glm::dvec3 p;
      ASSERT_TRUE(water::grid_point_on_plane(g, u, v, h, p));
      border.emplace_back(p.x, p.z);
    }
  }
  const std::vector<P2> hull = convex_hull(border);
  ASSERT_GE(hull.size(), 3u) << c.name;

  // Screen samples: base-plane hits and displaced-volume hits (each moved back by
  // any horizontal displacement of length D) must lie in the footprint.
  // Tolerance: 1e-7 of the distance from the camera (+ 1 um).
  const glm::dmat4 inv = glm::inverse(cam.view_proj);
  const std::vector<double> levels = {h, h - c.vol.down_m, h - 0.5 * c.vol.down_m, h + 0.5 * c.vol.up_m,
                                      h + c.vol.up_m};
  const double D = c.vol.horizontal_m;
  int plane_hits = 0, volume_hits = 0;
  double worst = -INFINITY;
  constexpr int kS = 41;
  for (int j = 0; j < kS; ++j)
    for (int i = 0; i < kS; ++i) {
      const double x = -1.0 + 2.0 * i / (kS - 1), y = -1.0 + 2.0 * j / (kS - 1);
      glm::dvec3 a, b;
      pixel_segment(inv, x, y, a, b);
      for (size_t l = 0; l < levels.size(); ++l) {
        glm::dvec3 X;
        if (!hit_level(a, b, levels[l], X)) continue;
        const double tol = 1e-7 * glm::length(X - cam.eye) + 1e-6;
        const int dirs = (D > 0) ? 8 : 0;
        for (int k = 0; k <= dirs; ++k) {
          P2 q(X.x, X.z);
          if (k > 0) q -= D * P2(std::cos(k * 0.7853981633974483), std::sin(k * 0.7853981633974483));
          const double out = outside_distance(hull, q);
          worst = std::max(worst, out / tol);
          ASSERT_LE(out, tol) << c.name << " pixel (" << x << ", " << y << ") level " << levels[l] << " dir " << k
                              << " hit (" << X.x << ", " << X.y << ", " << X.z << ")";
        }
        (l == 0 ? plane_hits : volume_hits)++;
      }
    }
  if (c.min_fraction >= 0) {
    EXPECT_GT(plane_hits, 0) << c.name << ": base plane expected on screen";
  }
  EXPECT_GT(plane_hits + volume_hits, 0) << c.name << ": visible grid but no water on screen";
}

INSTANTIATE_TEST_SUITE_P(Cases, ProjectedGridCase, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

TEST(ProjectedGrid, RejectsBadInput) {
  const TestCamera cam = make_camera({0, 2, 0}, 0, 0, 60, kAspect, 0.1, 1000);
  EXPECT_THROW(water::build_projected_grid(cam.view_proj, cam.eye, WaterVolume{0, -1, 1, 0}), snell::Error);
  EXPECT_THROW(water::build_projected_grid(cam.view_proj, cam.eye, WaterVolume{NAN, 1, 1, 0}), snell::Error);
  EXPECT_THROW(water::build_projected_grid(glm::dmat4(0.0), cam.eye, WaterVolume{}), snell::Error);
}

// Sweep pitch from straight down to straight up, from above and below the water:
// never NaN, and visibility matches an independent test (some frustum corner
// or edge reaches the slab, checked by dense sampling of the camera rays).
TEST(ProjectedGrid, PitchSweepAboveAndBelow) {
  for (double eye_y : {2.0, 0.0, -2.0})
    for (double pitch = -90; pitch <= 90; pitch += 7.5) {
      const TestCamera cam = make_camera({0, eye_y, 0}, pitch, 17, 50, kAspect, 0.1, 2000);
      const water::ProjectedGrid g = water::build_projected_grid(cam.view_proj, cam.eye, kCalm);
      ASSERT_TRUE(finite(g.grid_to_world_ray)) << eye_y << " " << pitch;
      const glm::dmat4 inv = glm::inverse(cam.view_proj);
      bool sees = false;
      for (int j = 0; j <= 20 && !sees; ++j)
        for (int i = 0; i <= 20 && !sees; ++i) {
          glm::dvec3 a, b;
          pixel_segment(inv, -1 + i / 10.0, -1 + j / 10.0, a, b);
          const double lo = std::min(a.y, b.y), hi = std::max(a.y, b.y);
          sees = hi >= -kCalm.down_m && lo <= kCalm.up_m;
        }
      EXPECT_EQ(g.visible, sees) << "eye_y " << eye_y << " pitch " << pitch;
      if (!g.visible) continue;
      for (int k = 0; k < 16; ++k) {
        glm::dvec3 p;
        EXPECT_TRUE(water::grid_point_on_plane(g, (k % 4) / 3.0, (k / 4) / 3.0, 0.0, p));
      }
    }
}

// A rolled camera (the projector has no roll): still finite, every vertex on the
// plane, and the base plane on screen (measured fraction printed; >= 0.2 required:
// the zero-roll projector's rectangle covers a rotated footprint).
TEST(ProjectedGrid, RolledCamera) {
  for (double roll_deg : {30.0, 90.0, 150.0}) {
    const double r = radians(roll_deg);
    const glm::dvec3 eye(0, 5, 0);
    const glm::dvec3 dir = glm::normalize(glm::dvec3(0, -0.3, -1));
    const glm::dvec3 right0 = glm::normalize(glm::cross(dir, glm::dvec3(0, 1, 0)));
    const glm::dvec3 up0 = glm::cross(right0, dir);
    const glm::dvec3 up = std::cos(r) * up0 + std::sin(r) * right0;
    const TestCamera base = make_camera(eye, 0, 0, 60, kAspect, 0.1, 3000);
    // Same projection as make_camera, rolled view.
    const glm::dmat4 proj = base.view_proj * glm::inverse(glm::lookAtRH(eye, eye + glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0)));
    const glm::dmat4 vp = proj * glm::lookAtRH(eye, eye + dir, up);
    const water::ProjectedGrid g = water::build_projected_grid(vp, eye, kCalm);
    ASSERT_TRUE(g.visible) << roll_deg;
    ASSERT_TRUE(finite(g.grid_to_world_ray));
    for (int k = 0; k < 64; ++k) {
      glm::dvec3 p;
      EXPECT_TRUE(water::grid_point_on_plane(g, (k % 8) / 7.0, (k / 8) / 7.0, 0.0, p)) << roll_deg;
    }
    const double frac = water::on_screen_fraction(g, vp, 0.0, 64);
    std::printf("[ fraction ] rolled_%-21.0f %.4f\n", roll_deg, frac);
    EXPECT_GE(frac, 0.2) << roll_deg;
  }
}

} // namespace
} // namespace snell::test_grid
