#include "engine/image/tonemap.hpp"

#include "engine/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace snell::image {

double srgb_oetf(double x) {
  if (!(x > 0.0)) return 0.0; // also NaN
  if (x >= 1.0) return 1.0;
  return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

double srgb_eotf(double s) {
  if (!(s > 0.0)) return 0.0;
  if (s >= 1.0) return 1.0;
  return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
}

float aces_fitted(float x) {
  if (std::isnan(x)) return 0.0f;
  if (std::isinf(x)) return x > 0 ? 1.0f : 0.0f;
  if (x <= 0.0f) return 0.0f;
  const double d = x;
  const double v = (d * (2.51 * d + 0.03)) / (d * (2.43 * d + 0.59) + 0.14);
  return float(std::clamp(v, 0.0, 1.0));
}

uint8_t linear_to_srgb8(float x) {
  if (std::isnan(x)) return 0;
  return uint8_t(std::lround(255.0 * srgb_oetf(double(x))));
}

namespace {
uint8_t alpha8(float a) {
  if (std::isnan(a)) return 255;
  return uint8_t(std::lround(255.0 * std::clamp(double(a), 0.0, 1.0)));
}
} // namespace

std::vector<uint8_t> tonemap_to_srgb8(const FloatImage& image, float exposure, ToneCurve curve) {
  if (image.channels == 0 || image.channels > 4 || image.channels == 2)
    bad_input("tonemap_to_srgb8: image has {} channels, expected 1, 3 or 4", image.channels);
  const size_t n = size_t(image.width) * image.height;
  if (image.data.size() != n * image.channels)
    bad_input("tonemap_to_srgb8: data holds {} floats, expected {}x{}x{}", image.data.size(), image.width,
              image.height, image.channels);
  auto colour = [&](float v) -> uint8_t {
    const float e = exposure * v;
    if (std::isnan(e)) return 0;
    return linear_to_srgb8(curve == ToneCurve::AcesFitted ? aces_fitted(e) : e);
  };
  std::vector<uint8_t> out(n * 4);
  const uint32_t c = image.channels;
  for (size_t i = 0; i < n; ++i) {
    const float* p = image.data.data() + i * c;
    uint8_t* o = out.data() + i * 4;
    if (c == 1) {
      o[0] = o[1] = o[2] = colour(p[0]);
      o[3] = 255;
    } else {
      o[0] = colour(p[0]);
      o[1] = colour(p[1]);
      o[2] = colour(p[2]);
      o[3] = c == 4 ? alpha8(p[3]) : 255;
    }
  }
  return out;
}

} // namespace snell::image
