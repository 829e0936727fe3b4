#pragma once
// cube_<object>/<face>/copy (transfer): one rendered face (a square HDR
// target) into mip 0 of its layer of a dynamic cube map; then
// cube_<object>/mip<m> (transfer): each mip of the faces rendered this frame
// blitted from the one above it (a 2x2 box, linearly filtered). The cube is
// graph history: the faces not rendered this frame keep what earlier frames
// left in them, mips and all.
#include "engine/graph/graph.hpp"

#include <cstdint>
#include <vector>

namespace snell::passes {

// Returns the cube's new version. face: 0..5 (the Vulkan layer order).
// layers > 1: the target's layers 0..layers-1 into faces face.. (the six
// faces of a multiview pass, engine/render/cube_multiview.hpp).
graph::ImageHandle add_cube_face_copy_pass(graph::Graph& g, graph::ImageHandle face_target, graph::ImageHandle cube,
                                           uint32_t face, uint32_t size, uint32_t layers = 1);

// Mips 1..mips-1 of `faces`, level by level (one pass a level). filter: the
// blit's (linear where the format allows it). Returns the cube's new version.
graph::ImageHandle add_cube_mip_passes(graph::Graph& g, graph::ImageHandle cube, const std::vector<uint32_t>& faces,
                                       uint32_t size, uint32_t mips, VkFilter filter);

} // namespace snell::passes
