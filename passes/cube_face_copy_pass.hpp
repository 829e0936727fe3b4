#pragma once
// cube_<object>/<face>/copy (transfer): one rendered face (a square HDR
// target) into its layer of a dynamic cube map. The cube is graph history:
// the faces not copied this frame keep what earlier frames left in them.
#include "engine/graph/graph.hpp"

#include <cstdint>

namespace snell::passes {

// Returns the cube's new version. face: 0..5 (the Vulkan layer order).
graph::ImageHandle add_cube_face_copy_pass(graph::Graph& g, graph::ImageHandle face_target, graph::ImageHandle cube,
                                           uint32_t face, uint32_t size);

} // namespace snell::passes
