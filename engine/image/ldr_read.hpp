#pragma once
// Reading 8-bit textures (PNG through stb_image, JPEG through libjpeg-turbo:
// the formats glTF allows) as RGBA8, for object textures. Colour textures are sRGB-encoded, as glTF
// and PNG have them; the sampler decodes them (VK_FORMAT_R8G8B8A8_SRGB).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace snell::image {

struct Rgba8Image {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;  // row-major, top row first
};

// Upper bounds checked before decoding (from the header): a side and the pixel count.
constexpr uint32_t kMaxTextureSide = 16384;
constexpr uint64_t kMaxTexturePixels = uint64_t(1) << 26;  // 64 Mpix = 256 MiB as RGBA8

// Throws snell::Error BadInput naming the file: missing, unreadable, not an
// image stb_image knows, broken, or over the limits above.
Rgba8Image read_ldr_rgba8(const std::filesystem::path& file);
// The same from bytes already in memory (glTF buffer views); origin names them.
Rgba8Image decode_ldr_rgba8(const uint8_t* data, size_t size, const std::string& origin);

} // namespace snell::image
