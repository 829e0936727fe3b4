// scene::Water -> water::OceanParams mapping and the loop period choice (CPU only).
#include "engine/render/ocean.hpp"
#include "water/dispersion.hpp"

#include <gtest/gtest.h>

namespace snell::test {
namespace {

TEST(OceanParams, CompassDirectionsBecomeFromPlusX) {
  scene::Water w;
  w.wind_direction_deg = 90.0;  // toward +X
  EXPECT_DOUBLE_EQ(render::ocean_params(w).wind_direction_deg, 0.0);
  w.wind_direction_deg = 0.0;   // toward +Z
  EXPECT_DOUBLE_EQ(render::ocean_params(w).wind_direction_deg, 90.0);
}

TEST(OceanParams, FieldsCarryOver) {
  scene::Water w;
  w.spectrum = scene::Water::Spectrum::Tma;
  w.spreading = scene::Water::Spreading::DonelanBanner;
  w.wind_speed = 7.5, w.fetch_km = 42, w.depth_m = 12, w.swell = 0.25, w.gamma = 2.0;
  w.patch_m = 333, w.resolution = 128, w.choppiness = 0.7, w.seed = 99;
  auto p = render::ocean_params(w);
  EXPECT_EQ(p.spectrum, water::SpectrumKind::Tma);
  EXPECT_EQ(p.spreading, water::SpreadingKind::DonelanBanner);
  EXPECT_EQ(p.wind_speed, 7.5);
  EXPECT_EQ(p.fetch_km, 42);
  EXPECT_EQ(p.depth_m, 12);
  EXPECT_EQ(p.swell, 0.25);
  EXPECT_EQ(p.gamma, 2.0);
  EXPECT_EQ(p.patch_m, 333);
  EXPECT_EQ(p.resolution, 128);
  EXPECT_EQ(p.choppiness, 0.7);
  EXPECT_EQ(p.seed, 99u);
}

TEST(OceanParams, LoopPeriodResolvesTheFundamental) {
  for (double patch : {1.0, 100.0, 1000.0, 5000.0}) {
    water::OceanParams p;
    p.patch_m = patch;
    const double t = render::ocean_loop_period(p);
    EXPECT_GE(t, 200.0);
    EXPECT_LE(t, 1e4);
    const double w = water::dispersion_omega(2.0 * 3.141592653589793 / patch, p.depth_m);
    if (t < 1e4) {
      EXPECT_GE(w * t / (2.0 * 3.141592653589793), 64.0 - 1e-9) << patch;
    }
  }
}

} // namespace
} // namespace snell::test
