#include "engine/image/image_error.hpp"
#include "engine/core/error.hpp"
#include "engine/image/tonemap.hpp"

#include <algorithm>
#include <cmath>

namespace snell::image {

ImageError srgb_error(const FloatImage& image, const FloatImage& reference, float exposure,
                      const std::vector<bool>& mask) {
  if (image.width != reference.width || image.height != reference.height)
    bad_input("image error: {}x{} against a {}x{} reference", image.width, image.height, reference.width,
              reference.height);
  const size_t n = size_t(image.width) * image.height;
  if (!mask.empty() && mask.size() != n) bad_input("image error: a mask of {} flags for {} pixels", mask.size(), n);
  const auto a = tonemap_to_srgb8(image, exposure), b = tonemap_to_srgb8(reference, exposure);
  ImageError e;
  double se = 0;
  size_t over = 0;
  for (size_t p = 0; p < n; ++p) {
    if (!mask.empty() && !mask[p]) continue;
    double worst = 0;
    for (int c = 0; c < 3; ++c) {
      const double d = std::abs(double(a[p * 4 + c]) - double(b[p * 4 + c])) / 255.0;
      se += d * d;
      worst = std::max(worst, d);
    }
    e.max = std::max(e.max, worst);
    over += worst > 0.05;
    ++e.pixels;
  }
  if (e.pixels) {
    e.rmse = std::sqrt(se / (3.0 * double(e.pixels)));
    e.over_005 = double(over) / double(e.pixels);
  }
  return e;
}

} // namespace snell::image
