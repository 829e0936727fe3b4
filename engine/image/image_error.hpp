#pragma once
// How far one image is from another as it is seen: both tone-mapped to sRGB
// 8-bit (engine/image/tonemap.hpp) and compared per channel in [0, 1]. The
// error report's image metric, and the renderer tests'.
#include "engine/image/float_image.hpp"

#include <vector>

namespace snell::image {

struct ImageError {
  double rmse = 0;            // over the pixels compared and their R, G, B
  double max = 0;             // largest channel difference
  double over_005 = 0;        // fraction of the pixels with a channel off by more than 0.05
  size_t pixels = 0;          // compared
};

// `mask` (optional, one flag per pixel) picks the pixels compared; empty: all.
// The images must be the same size (snell::Error otherwise).
ImageError srgb_error(const FloatImage& image, const FloatImage& reference, float exposure = 1.0f,
                      const std::vector<bool>& mask = {});

} // namespace snell::image
