#pragma once
// ExrLimits: what the EXR loader accepts before it decodes anything.
// Every limit is checked against the file's header (and size) first, so a
// damaged or hostile file is refused before OpenEXR allocates or decodes.
#include <cstdint>

namespace snell::image {

struct ExrLimits {
  uint64_t max_pixels = 64ull << 20;     // width * height of the data window (level 0)
  uint32_t max_dim = 32768;              // width, height, tile width, tile height
  uint64_t max_file_bytes = 1ull << 30;  // size of the file on disk
  int max_channels = 64;                 // channels in the header
};

} // namespace snell::image
