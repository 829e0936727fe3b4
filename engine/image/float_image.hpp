#pragma once
// FloatImage: a plain CPU float image, interleaved channels, row-major,
// top row first (row 0 is the top of the picture, as in OpenEXR's y-down
// pixel space and in PNG).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace snell::image {

struct FloatImage {
  uint32_t width = 0;
  uint32_t height = 0;
  uint32_t channels = 0;   // values per pixel (4 for RGBA)
  std::vector<float> data; // width * height * channels floats

  FloatImage() = default;
  FloatImage(uint32_t w, uint32_t h, uint32_t c, float fill = 0.0f)
      : width(w), height(h), channels(c),
        data(size_t(w) * size_t(h) * size_t(c), fill) {}

  size_t index(uint32_t x, uint32_t y, uint32_t c = 0) const {
    return (size_t(y) * width + x) * channels + c;
  }
  // Pointer to the first channel of pixel (x, y); no bounds check.
  float* pixel(uint32_t x, uint32_t y) { return data.data() + index(x, y); }
  const float* pixel(uint32_t x, uint32_t y) const { return data.data() + index(x, y); }
  float& at(uint32_t x, uint32_t y, uint32_t c) { return data[index(x, y, c)]; }
  float at(uint32_t x, uint32_t y, uint32_t c) const { return data[index(x, y, c)]; }
  bool empty() const { return width == 0 || height == 0 || channels == 0; }
};

} // namespace snell::image
