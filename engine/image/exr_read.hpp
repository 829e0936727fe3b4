#pragma once
// EXR reading. Every file is validated against ExrLimits (size, magic,
// header, data window, tiles, channels) before decoding; every failure is a
// snell::Error (ErrorKind::BadInput) whose message names the file and what
// is wrong (OpenEXR's own exception text included for damaged data).
// Only the top (full-resolution) level of mip/rip-mapped files is read.
#include "engine/image/envmap.hpp"
#include "engine/image/exr_limits.hpp"
#include "engine/image/float_image.hpp"

#include <filesystem>

namespace snell::image {

// RGBA float image (channels == 4), top row first. Channel mapping:
// R, G, B, A by name; a missing R/G/B reads 0 and a missing A reads 1; a
// file with Y (luminance) but no R/G/B has Y replicated into R, G and B.
// A file with none of R, G, B, Y is an error (the message lists its channels).
// Pixel (0, 0) is the top-left of the file's data window (its origin is dropped).
FloatImage read_exr_rgba(const std::filesystem::path& file, ExrLimits limits = {});

// Environment map. The layout comes from the file's "envmap" attribute
// (Imf::ENVMAP_LATLONG / ENVMAP_CUBE); without one the file is lat-long if
// width == 2 * height, else an error. Lat-long maps must have width ==
// 2 * height, cube maps height == 6 * width.
EnvMap read_envmap(const std::filesystem::path& file, ExrLimits limits = {});

} // namespace snell::image
