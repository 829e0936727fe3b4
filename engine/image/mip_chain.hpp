#pragma once
// The mip chain of an RGBA8 texture (each level half the last, down to 1x1),
// by a 2x2 box filter: sRGB-encoded colour channels are averaged as linear
// light and encoded again; alpha and linear textures are averaged as stored.
#include "engine/image/ldr_read.hpp"

#include <vector>

namespace snell::image {

// Level 0 is img itself; level k is max(1, w >> k) x max(1, h >> k) (odd
// sizes: the last row or column folds into the one before it).
std::vector<Rgba8Image> mip_chain(const Rgba8Image& img, bool srgb);

} // namespace snell::image
