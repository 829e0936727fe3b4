#pragma once
// EXR writing: single-part scan-line files, FLOAT channels, ZIP compression
// (lossless, so floats round-trip exactly). Written atomically (see
// atomic_write.hpp). Errors: snell::Error (BadInput) naming the file.
#include "engine/image/float_image.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace snell::image {

// Writes channels R, G, B, A. image.channels must be 4 (RGBA); 3 (RGB,
// written without A) is accepted too.
void write_exr_rgba(const std::filesystem::path& file, const FloatImage& image);

// Writes arbitrary named FLOAT channels (e.g. "height", "dx", "dz",
// "jacobian"), each a tightly packed w*h array, row-major, top row first.
void write_exr_channels(const std::filesystem::path& file, uint32_t w, uint32_t h,
                        const std::vector<std::pair<std::string, const float*>>& channels);

} // namespace snell::image
