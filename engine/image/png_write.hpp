#pragma once
// PNG writing (8-bit RGBA, sRGB-encoded values as given) via stb_image_write,
// written atomically (see atomic_write.hpp). Errors: snell::Error naming the file.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace snell::image {

// rgba8: w * h * 4 bytes, row-major, top row first.
void write_png_srgb8(const std::filesystem::path& file, uint32_t w, uint32_t h, const std::vector<uint8_t>& rgba8);

} // namespace snell::image
