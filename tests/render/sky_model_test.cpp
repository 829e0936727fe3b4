// The analytic sky and sun (engine/render/sky_model.cpp) against physics:
// - the sun's transmittance exp(-tau m) follows Kasten & Young's (1989)
//   relative air mass m, published as 37.92 at the horizon and 0.9997 at the
//   zenith, so ln T(horizon) / ln T(zenith) = 37.92 / 0.9997 in every channel
//   whatever the optical depths tau;
// - a low sun is redder (shorter wavelengths have the larger optical depth);
// - the sky is symmetric about the sun's vertical plane (Perez et al. depend
//   on the zenith angle and the angle to the sun only), and brightens toward
//   the sun along that plane (the circumsolar region).
#include "engine/render/sky_model.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>

namespace snell::test {
namespace {

glm::dvec3 from_elevation(double elev_deg, double azimuth_deg = 30) {
  const double e = elev_deg * M_PI / 180, a = azimuth_deg * M_PI / 180;
  return {std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)};
}

glm::dvec3 transmittance(double elev_deg) {
  return render::sun_radiance({from_elevation(elev_deg), 3.0}) / render::kSunRadianceTop;
}

TEST(SkyModel, SunFollowsKastenYoungAirMass) {
  const glm::dvec3 horizon = transmittance(0), zenith = transmittance(90);
  for (int c = 0; c < 3; ++c) {
    ASSERT_GT(horizon[c], 0);
    ASSERT_LT(zenith[c], 1);
    const double ratio = std::log(horizon[c]) / std::log(zenith[c]);
    std::printf("channel %d: ln T(horizon) / ln T(zenith) = %.4f (Kasten & Young: %.4f)\n", c, ratio, 37.92 / 0.9997);
    EXPECT_NEAR(ratio, 37.92 / 0.9997, 0.02) << "channel " << c;
  }
}

TEST(SkyModel, LowSunIsRedder) {
  double previous = 0;
  for (double elev : {90.0, 45.0, 20.0, 5.0, 0.0}) {
    const glm::dvec3 t = transmittance(elev);
    const double red_over_blue = t.r / t.b;
    EXPECT_GT(red_over_blue, previous) << "elevation " << elev;
    previous = red_over_blue;
  }
  EXPECT_EQ(render::sun_radiance({from_elevation(-5), 3.0}), glm::dvec3(0)) << "no sun below the horizon";
}

TEST(SkyModel, SymmetricAboutTheSunsVerticalAndBrighterTowardTheSun) {
  const double sun_azimuth = 30, sun_elev = 25;
  const render::SkyParams p{from_elevation(sun_elev, sun_azimuth), 3.0};
  for (double elev : {5.0, 20.0, 45.0, 70.0})
    for (double off : {10.0, 40.0, 90.0, 150.0}) {
      const glm::dvec3 a = render::sky_radiance(p, from_elevation(elev, sun_azimuth + off));
      const glm::dvec3 b = render::sky_radiance(p, from_elevation(elev, sun_azimuth - off));
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 1e-9 * std::abs(a[c]) + 1e-12) << elev << " " << off;
    }
  // Along the sun's vertical, from 60 deg above the sun down to 3 deg above it: brighter each step.
  double previous = 0;
  for (double elev : {85.0, 70.0, 55.0, 40.0, 32.0, 28.0}) {
    const glm::dvec3 r = render::sky_radiance(p, from_elevation(elev, sun_azimuth));
    const double luminance = 0.2126 * r.r + 0.7152 * r.g + 0.0722 * r.b;
    EXPECT_GT(luminance, previous) << "elevation " << elev;
    previous = luminance;
  }
}

} // namespace
} // namespace snell::test
