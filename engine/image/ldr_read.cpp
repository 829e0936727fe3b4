#include "engine/image/ldr_read.hpp"

#include "engine/core/error.hpp"
#include "engine/image/jpeg_decode.hpp"

#include <climits>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

// One private copy of stb_image, for PNG only: JPEG goes through libjpeg-turbo
// (jpeg_decode.hpp says why), HDR environments through OpenEXR.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO
#define STBI_ONLY_PNG
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb_image.h>
#pragma GCC diagnostic pop

namespace snell::image {
namespace {

// The PNG with its empty IDAT chunks left out, or an empty vector when it has
// none. Debian 12's stb_image hands memcpy a null destination when a PNG's
// first IDAT chunk is empty (its data buffer is not allocated yet):
// undefined behaviour, found by fuzz_gltf under UBSan. An empty IDAT carries
// no data, so leaving it out changes nothing else. A chunk that runs past the
// end stops the walk: stb then reports the file as broken.
std::vector<uint8_t> without_empty_idat(const uint8_t* data, size_t size) {
  static const uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (size < 8 || std::memcmp(data, kSignature, 8) != 0) return {};
  std::vector<std::pair<size_t, size_t>> empty;  // [begin, end) of each empty IDAT chunk
  for (size_t at = 8; size - at >= 12;) {
    const uint32_t length = uint32_t(data[at]) << 24 | uint32_t(data[at + 1]) << 16 | uint32_t(data[at + 2]) << 8 |
                            uint32_t(data[at + 3]);
    if (length > size - at - 12) break;
    if (length == 0 && std::memcmp(data + at + 4, "IDAT", 4) == 0) empty.emplace_back(at, at + 12);
    at += 12 + size_t(length);
  }
  if (empty.empty()) return {};
  std::vector<uint8_t> out;
  out.reserve(size);
  size_t from = 0;
  for (const auto& [begin, end] : empty) out.insert(out.end(), data + from, data + begin), from = end;
  out.insert(out.end(), data + from, data + size);
  return out;
}

} // namespace

Rgba8Image decode_ldr_rgba8(const uint8_t* data, size_t size, const std::string& origin) {
  if (size == 0) bad_input("{}: empty image data", origin);
  if (size > size_t(INT_MAX)) bad_input("{}: {} bytes of image data is more than stb_image reads", origin, size);
  if (size >= 3 && data[0] == 0xFF && data[1] == 0xD8 && data[2] == 0xFF) {  // JPEG
    detail::JpegResult j = detail::decode_jpeg(data, size, kMaxTextureSide, kMaxTexturePixels);
    if (!j.error.empty()) bad_input("{}: {}", origin, j.error);
    return {j.width, j.height, std::move(j.rgba)};
  }
  const std::vector<uint8_t> stripped = without_empty_idat(data, size);
  if (!stripped.empty()) data = stripped.data(), size = stripped.size();
  int w = 0, h = 0, comp = 0;
  if (!stbi_info_from_memory(data, int(size), &w, &h, &comp))
    bad_input("{}: not a readable image ({})", origin, stbi_failure_reason());
  if (w <= 0 || h <= 0 || uint32_t(w) > kMaxTextureSide || uint32_t(h) > kMaxTextureSide ||
      uint64_t(w) * uint64_t(h) > kMaxTexturePixels)
    bad_input("{}: image of {} x {} pixels is over the texture limits ({} a side, {} pixels)", origin, w, h,
              kMaxTextureSide, kMaxTexturePixels);
  stbi_uc* pixels = stbi_load_from_memory(data, int(size), &w, &h, &comp, 4);
  if (!pixels) bad_input("{}: broken image ({})", origin, stbi_failure_reason());
  Rgba8Image out;
  out.width = uint32_t(w);
  out.height = uint32_t(h);
  out.rgba.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
  stbi_image_free(pixels);
  return out;
}

Rgba8Image read_ldr_rgba8(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) bad_input("{}: texture file not found", file.string());
  std::ifstream in(file, std::ios::binary);
  if (!in) bad_input("{}: cannot open texture file", file.string());
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decode_ldr_rgba8(bytes.data(), bytes.size(), file.string());
}

} // namespace snell::image
