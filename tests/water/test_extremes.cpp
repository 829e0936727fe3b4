// Extreme but valid inputs never produce NaN/Inf; impossible inputs throw
// snell::Error(BadInput) naming the field and value.
#include "engine/core/error.hpp"
#include "water/amplitudes.hpp"
#include "water/hs.hpp"
#include "water/ocean_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace snell::water;

namespace {
bool all_finite(const OceanSpectrumGridD& g) {
  for (auto v : g.h0)
    if (!std::isfinite(v.real()) || !std::isfinite(v.imag())) return false;
  for (double w : g.omega)
    if (!std::isfinite(w)) return false;
  return true;
}
bool all_finite(const OceanFields& f) {
  for (const auto* v : {&f.height, &f.dx, &f.dz, &f.slope_x, &f.slope_z, &f.jacobian})
    for (double x : *v)
      if (!std::isfinite(x)) return false;
  for (const auto& n : f.normal)
    if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) return false;
  return true;
}
} // namespace

TEST(Extremes, SweepHasNoNanOrInf) {
  int cases = 0;
  for (SpectrumKind kind : {SpectrumKind::Phillips, SpectrumKind::PiersonMoskowitz, SpectrumKind::Jonswap,
                            SpectrumKind::Tma})
    for (SpreadingKind spread : {SpreadingKind::Cos2s, SpreadingKind::DonelanBanner, SpreadingKind::Cos2})
      for (double wind : {0.0, 0.3, 10.0, 60.0})
        for (double depth : {0.05, 3.0, 1e4})
          for (double fetch_km : {0.1, 100.0, 1e6})
            for (double patch : {1.0, 300.0, 1e4}) {
              OceanParams p;
              p.spectrum = kind;
              p.spreading = spread;
              p.wind_speed = wind;
              p.depth_m = depth;
              p.fetch_km = fetch_km;
              p.patch_m = patch;
              p.resolution = 16;
              p.swell = 0.5;
              p.small_wave_m = kind == SpectrumKind::Phillips ? 0.01 * patch : 0.0;
              const OceanSpectrumGridD g = build_spectrum_grid_double(p);
              ASSERT_TRUE(all_finite(g)) << to_string(kind) << " U " << wind << " h " << depth
                                         << " F " << fetch_km << " L " << patch;
              const OceanFields f = evaluate_ocean(g, 1e7, 1.0);
              ASSERT_TRUE(all_finite(f));
              const Spectrum s(spectrum_params(p));
              ASSERT_TRUE(std::isfinite(m0(s)));
              ASSERT_TRUE(std::isfinite(band_m0(s, patch, 16)));
              if (wind == 0.0) {
                for (auto v : g.h0) ASSERT_EQ(v, std::complex<double>(0.0));
                for (double h : f.height) ASSERT_EQ(h, 0.0);
                ASSERT_EQ(m0(s), 0.0);
              }
              ++cases;
            }
  EXPECT_EQ(cases, 4 * 3 * 4 * 3 * 3 * 3);
}

TEST(Extremes, Resolutions) {
  for (int n : {16, 32, 64, 128}) {
    OceanParams p;
    p.resolution = n;
    EXPECT_TRUE(all_finite(build_spectrum_grid_double(p)));
  }
  OceanParams p;
  p.resolution = 1024;
  p.patch_m = 2000.0;
  const OceanSpectrumGrid g = build_spectrum_grid(p);
  ASSERT_EQ(g.h0.size(), 1024u * 1024u);
  double energy = 0.0;
  for (auto v : g.h0) {
    ASSERT_TRUE(std::isfinite(v.real()) && std::isfinite(v.imag()));
    energy += std::norm(std::complex<double>(v.real(), v.imag()));
  }
  EXPECT_GT(energy, 0.0);
}

// Same seed, same k => same amplitude at any N (counter keyed by the wave index).
TEST(Extremes, AmplitudeIndependentOfResolution) {
  OceanParams p;
  p.resolution = 32;
  const OceanSpectrumGridD a = build_spectrum_grid_double(p);
  p.resolution = 64;
  const OceanSpectrumGridD b = build_spectrum_grid_double(p);
  EXPECT_EQ(a.h0[3 * 32 + 5], b.h0[3 * 64 + 5]);
  EXPECT_EQ(a.h0[(32 - 4) * 32 + 7], b.h0[(64 - 4) * 64 + 7]);
}

namespace {
void expect_bad(const OceanParams& p, const std::string& field, const std::string& value) {
  try {
    build_spectrum_grid(p);
    ADD_FAILURE() << "no error for " << field;
  } catch (const snell::Error& e) {
    EXPECT_EQ(e.kind(), snell::ErrorKind::BadInput);
    const std::string m = e.what();
    EXPECT_NE(m.find(field), std::string::npos) << m;
    EXPECT_NE(m.find(value), std::string::npos) << m;
  }
}
} // namespace

TEST(Extremes, ImpossibleValuesThrowBadInput) {
  OceanParams p;
  { auto q = p; q.wind_speed = -1.0; expect_bad(q, "wind_speed", "-1"); }
  { auto q = p; q.wind_speed = NAN; expect_bad(q, "wind_speed", "nan"); }
  { auto q = p; q.resolution = 100; expect_bad(q, "resolution", "100"); }
  { auto q = p; q.resolution = 8; expect_bad(q, "resolution", "8"); }
  { auto q = p; q.resolution = 8192; expect_bad(q, "resolution", "8192"); }
  { auto q = p; q.depth_m = 0.0; expect_bad(q, "depth_m", "0"); }
  { auto q = p; q.depth_m = -5.0; expect_bad(q, "depth_m", "-5"); }
  { auto q = p; q.patch_m = 0.0; expect_bad(q, "patch_m", "0"); }
  { auto q = p; q.fetch_km = -2.0; expect_bad(q, "fetch_km", "-2"); }
  { auto q = p; q.swell = 1.5; expect_bad(q, "swell", "1.5"); }
  { auto q = p; q.gamma = 0.5; expect_bad(q, "gamma", "0.5"); }
  { auto q = p; q.choppiness = -1.0; expect_bad(q, "choppiness", "-1"); }
}
