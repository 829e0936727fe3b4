#pragma once
// JPEG decoding through libjpeg-turbo (Debian libjpeg-dev), for textures:
// stb_image's JPEG decoder in Debian 12 misbehaves on corrupt files (found by
// fuzzing the glTF loader: tests/fuzz/regressions/gltf/), libjpeg-turbo is
// fuzzed upstream (OSS-Fuzz). Internal to snell_image (ldr_read.cpp).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace snell::image::detail {

// RGBA8 pixels of a JPEG, or an error message (non-empty) and no pixels.
// Sizes are checked against the limits given before the pixels are allocated.
struct JpegResult {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;
  std::string error;
};
JpegResult decode_jpeg(const uint8_t* data, size_t size, uint32_t max_side, uint64_t max_pixels);

} // namespace snell::image::detail
