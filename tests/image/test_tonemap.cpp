// sRGB OETF and tone-mapping tests against the IEC 61966-2-1 formula and
// published reference values.
#include "engine/image/tonemap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace snell::image;

namespace {
// Independent reference: the IEC 61966-2-1 encoding, straight from the standard.
double ref_srgb(double x) { return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055; }
} // namespace

TEST(Tonemap, SrgbKnownPoints) {
  EXPECT_EQ(linear_to_srgb8(0.0f), 0);
  EXPECT_EQ(linear_to_srgb8(1.0f), 255);
  EXPECT_EQ(linear_to_srgb8(0.5f), 188);      // 255 * 0.735357 = 187.52
  EXPECT_EQ(linear_to_srgb8(0.18f), 118);     // middle grey: 255 * 0.461356 = 117.65
  EXPECT_EQ(linear_to_srgb8(0.0031308f), 10); // 255 * 0.04045 = 10.31
  EXPECT_NEAR(srgb_oetf(0.5), 0.735356983, 1e-9);
  // Continuity at the 0.0031308 boundary: both branches agree to ~1e-7.
  EXPECT_NEAR(12.92 * 0.0031308, 1.055 * std::pow(0.0031308, 1 / 2.4) - 0.055, 2e-7);
  EXPECT_DOUBLE_EQ(srgb_oetf(0.003), 12.92 * 0.003);
  EXPECT_DOUBLE_EQ(srgb_oetf(0.004), 1.055 * std::pow(0.004, 1 / 2.4) - 0.055);
  for (int i = 0; i <= 1000; ++i) {
    const double x = i / 1000.0;
    EXPECT_NEAR(srgb_oetf(x), ref_srgb(x), 1e-12) << x;
    EXPECT_EQ(linear_to_srgb8(float(x)), int(std::floor(255.0 * ref_srgb(double(float(x))) + 0.5))) << x;
  }
}

TEST(Tonemap, SrgbRoundTrips) {
  for (int v = 0; v < 256; ++v) {
    const double lin = srgb_eotf(v / 255.0);
    EXPECT_NEAR(srgb_oetf(lin), v / 255.0, 1e-12);
    EXPECT_EQ(linear_to_srgb8(float(lin)), v);
  }
}

TEST(Tonemap, NonFiniteAndOutOfRange) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(linear_to_srgb8(nan), 0);
  EXPECT_EQ(linear_to_srgb8(inf), 255);
  EXPECT_EQ(linear_to_srgb8(-inf), 0);
  EXPECT_EQ(linear_to_srgb8(-0.5f), 0);
  EXPECT_EQ(linear_to_srgb8(7.0f), 255);
  FloatImage im(4, 1, 4);
  const float px[4][4] = {{nan, inf, -inf, nan}, {1, 1, 1, 0.5f}, {0, 0, 0, 2}, {0.5f, 0.5f, 0.5f, -1}};
  for (int i = 0; i < 4; ++i)
    for (int c = 0; c < 4; ++c) im.at(i, 0, c) = px[i][c];
  const auto out = tonemap_to_srgb8(im, 1.0f);
  EXPECT_EQ(out[0], 0);
  EXPECT_EQ(out[1], 255);
  EXPECT_EQ(out[2], 0);
  EXPECT_EQ(out[3], 255); // NaN alpha -> opaque
  EXPECT_EQ(out[7], 128); // alpha 0.5 -> 127.5 -> 128 (linear, not sRGB encoded)
  EXPECT_EQ(out[11], 255);
  EXPECT_EQ(out[15], 0);
}

TEST(Tonemap, AcesFittedCurveAndExposure) {
  // Narkowicz fit evaluated by hand: f(1) = 2.54 / 3.16, f(0.18) = 0.0594 / 0.3166.
  EXPECT_NEAR(aces_fitted(1.0f), 2.54 / 3.16, 1e-6);
  EXPECT_NEAR(aces_fitted(0.18f), (0.18 * (2.51 * 0.18 + 0.03)) / (0.18 * (2.43 * 0.18 + 0.59) + 0.14), 1e-6);
  EXPECT_EQ(aces_fitted(1e6f), 1.0f);
  EXPECT_EQ(aces_fitted(0.0f), 0.0f);
  FloatImage im(1, 1, 3);
  im.data = {0.25f, 0.5f, 1.0f};
  const auto one = tonemap_to_srgb8(im, 1.0f);
  const auto two = tonemap_to_srgb8(im, 2.0f);
  EXPECT_EQ(one[0], linear_to_srgb8(aces_fitted(0.25f)));
  EXPECT_EQ(one[2], linear_to_srgb8(float(2.54 / 3.16)));
  EXPECT_EQ(two[0], one[1]); // exposure is a linear multiplier: 2 * 0.25 == 0.5
  EXPECT_EQ(two[1], one[2]);
  EXPECT_EQ(one[3], 255);
  const auto clamp = tonemap_to_srgb8(im, 1.0f, ToneCurve::Clamp);
  EXPECT_EQ(clamp[1], 188);
  EXPECT_EQ(clamp[2], 255);
}
