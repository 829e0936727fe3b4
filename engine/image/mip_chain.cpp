#include "engine/image/mip_chain.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace snell::image {
namespace {

// IEC 61966-2-1 transfer functions.
double to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double to_srgb(double l) { return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055; }

const std::array<double, 256>& decode_table() {
  static const std::array<double, 256> t = [] {
    std::array<double, 256> a{};
    for (int i = 0; i < 256; ++i) a[size_t(i)] = to_linear(i / 255.0);
    return a;
  }();
  return t;
}

Rgba8Image half(const Rgba8Image& src, bool srgb) {
  Rgba8Image out;
  out.width = std::max(1u, src.width / 2);
  out.height = std::max(1u, src.height / 2);
  out.rgba.resize(size_t(out.width) * out.height * 4);
  const auto& lin = decode_table();
  for (uint32_t y = 0; y < out.height; ++y)
    for (uint32_t x = 0; x < out.width; ++x) {
      // The source texels folding into (x, y): 2x2, or 3 wide / tall at an odd last column / row.
      const uint32_t x0 = 2 * x, y0 = 2 * y;
      const uint32_t x1 = std::min(src.width, (x + 1 == out.width) ? src.width : x0 + 2);
      const uint32_t y1 = std::min(src.height, (y + 1 == out.height) ? src.height : y0 + 2);
      for (int c = 0; c < 4; ++c) {
        double sum = 0;
        int n = 0;
        for (uint32_t sy = y0; sy < std::max(y1, y0 + 1); ++sy)
          for (uint32_t sx = x0; sx < std::max(x1, x0 + 1); ++sx) {
            const uint8_t v = src.rgba[(size_t(std::min(sy, src.height - 1)) * src.width + std::min(sx, src.width - 1)) * 4 + size_t(c)];
            sum += (srgb && c < 3) ? lin[v] : v / 255.0;
            ++n;
          }
        double mean = sum / n;
        if (srgb && c < 3) mean = to_srgb(mean);
        out.rgba[(size_t(y) * out.width + x) * 4 + size_t(c)] = uint8_t(std::lround(std::clamp(mean, 0.0, 1.0) * 255.0));
      }
    }
  return out;
}

} // namespace

std::vector<Rgba8Image> mip_chain(const Rgba8Image& img, bool srgb) {
  std::vector<Rgba8Image> levels{img};
  while (levels.back().width > 1 || levels.back().height > 1) levels.push_back(half(levels.back(), srgb));
  return levels;
}

} // namespace snell::image
