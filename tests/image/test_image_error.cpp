// srgb_error: the error report's and the renderer tests' image metric, on
// images whose tone-mapped values are known: black (0) against a radiance
// bright enough to map to white (255), one channel at a time.
#include "engine/core/error.hpp"
#include "engine/image/image_error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace snell::image {
namespace {

TEST(ImageError, KnownDifferencesGiveTheirRmseMaxAndFraction) {
  FloatImage ref(4, 2, 4, 0.0f), img(4, 2, 4, 0.0f);
  EXPECT_EQ(srgb_error(img, ref).rmse, 0.0);
  // One pixel's red channel from black to white (ACES saturates at 1e4): one channel of 24 off by 1.
  img.at(1, 0, 0) = 1e4f;
  const ImageError e = srgb_error(img, ref);
  EXPECT_NEAR(e.rmse, std::sqrt(1.0 / 24.0), 1e-12);
  EXPECT_EQ(e.max, 1.0);
  EXPECT_EQ(e.over_005, 1.0 / 8.0);
  EXPECT_EQ(e.pixels, 8u);
  // The mask: only that pixel, or every pixel but it.
  std::vector<bool> only(8, false), others(8, true);
  only[1] = true, others[1] = false;
  EXPECT_NEAR(srgb_error(img, ref, 1.0f, only).rmse, std::sqrt(1.0 / 3.0), 1e-12);
  EXPECT_EQ(srgb_error(img, ref, 1.0f, others).rmse, 0.0);
  EXPECT_EQ(srgb_error(img, ref, 1.0f, others).pixels, 7u);
}

TEST(ImageError, MismatchedSizesAndMasksAreNamed) {
  const FloatImage a(4, 2, 4), b(2, 4, 4);
  try {
    srgb_error(a, b);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("4x2 against a 2x4"), std::string::npos) << e.what();
  }
  EXPECT_THROW(srgb_error(a, a, 1.0f, std::vector<bool>(3, true)), Error);
}

} // namespace
} // namespace snell::image
