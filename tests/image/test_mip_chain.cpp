// Texture mip chains against values worked out here: the level sizes, a box
// average of stored values for linear data and alpha, and of linear light
// for sRGB colour (the mean of black and white is 188, not 128).
#include "engine/image/mip_chain.hpp"

#include <gtest/gtest.h>

namespace snell::image {
namespace {

TEST(MipChain, LevelSizesDownToOne) {
  Rgba8Image img{5, 3, std::vector<uint8_t>(5 * 3 * 4, 7)};
  const auto m = mip_chain(img, false);
  ASSERT_EQ(m.size(), 3u);  // 5x3, 2x1, 1x1
  EXPECT_EQ(m[1].width, 2u);
  EXPECT_EQ(m[1].height, 1u);
  EXPECT_EQ(m[2].width, 1u);
  EXPECT_EQ(m[2].height, 1u);
  for (const auto& l : m)
    for (uint8_t v : l.rgba) EXPECT_EQ(v, 7);  // a flat image stays flat
}

TEST(MipChain, AveragesLinearLightForSrgbColour) {
  // 2x2: two black texels, two white; alpha 0 and 255 the same way.
  Rgba8Image img{2, 2, {0, 0, 0, 0, 255, 255, 255, 255, 0, 0, 0, 0, 255, 255, 255, 255}};
  const auto lin = mip_chain(img, false), srgb = mip_chain(img, true);
  ASSERT_EQ(lin.size(), 2u);
  EXPECT_EQ(lin[1].rgba, (std::vector<uint8_t>{128, 128, 128, 128}));  // (0 + 255) / 2 = 127.5, rounded
  // sRGB: linear 0.5 encodes as 0.7354 -> 187.5 -> 188; alpha stays linear.
  EXPECT_EQ(srgb[1].rgba, (std::vector<uint8_t>{188, 188, 188, 128}));
}

} // namespace
} // namespace snell::image
