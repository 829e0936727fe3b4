#pragma once
// check_exr_header: validates an EXR file's size, magic number and header
// (through OpenEXR's C core parser, which allocates nothing per pixel)
// against ExrLimits, before any pixel decoding. Throws snell::Error
// (BadInput) naming the file and what is wrong.
#include "engine/image/exr_limits.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace snell::image {

struct ExrChannelInfo {
  std::string name;
  int pixel_type = 0; // 0 uint, 1 half, 2 float (Imf::PixelType values)
};

struct ExrHeaderInfo {
  bool tiled = false;
  int min_x = 0, min_y = 0, max_x = 0, max_y = 0; // data window, inclusive
  uint32_t width = 0, height = 0;
  uint32_t tile_x = 0, tile_y = 0; // 0 for scan-line files
  std::vector<ExrChannelInfo> channels;
  std::optional<int> envmap; // Imf::Envmap value of the "envmap" attribute, if present
  uint64_t file_bytes = 0;
};

ExrHeaderInfo check_exr_header(const std::filesystem::path& file, const ExrLimits& limits = {});

} // namespace snell::image
