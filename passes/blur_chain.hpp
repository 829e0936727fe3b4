#pragma once
// The blurred chains that rough surfaces look up (a rough planar mirror's
// view, rough glass's backdrop): mip<m> (transfer) blits level m of each
// image from level m - 1 (a 2x2 box, linear), down to 1x1, one pass a level.
// Mip 0 is written by the caller. A level's texels are then the box means of
// the blocks of the screen they cover, looked up at the level of a lobe's
// footprint.
#include "engine/graph/graph.hpp"

#include <cstdint>
#include <vector>

namespace snell::passes {

// Levels down to 1x1 of a width x height image.
uint32_t blur_chain_mips(uint32_t width, uint32_t height);

// Mips 1..blur_chain_mips - 1 of each of `images` (width x height, one layer),
// in place; returns their new versions in the same order.
std::vector<graph::ImageHandle> add_blur_chain_mips(graph::Graph& g, std::vector<graph::ImageHandle> images,
                                                    uint32_t width, uint32_t height);

} // namespace snell::passes
