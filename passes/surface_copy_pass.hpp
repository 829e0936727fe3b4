#pragma once
// <producer>_copy (transfer): copies a surface's two texel buffers (n x n
// RGBA32F, row-major: displacement and normal + Jacobian) into its sampled
// images. The producers (water_waves, ocean_combine) write buffers because on
// CPU drivers an image store costs several times a buffer store plus this copy
// (water_waves at 512^2: 8.3 ms with image stores, 4.7 + 1.3 ms this way).
#include "engine/graph/graph.hpp"
#include "passes/water_waves_pass.hpp"

#include <string>

namespace snell::passes {

struct SurfaceTexels {
  graph::BufferHandle displacement, normal;
};

// Two transient texel buffers for an n x n surface, named "<prefix>_displacement_texels" etc.
SurfaceTexels create_surface_texels(graph::Graph& g, const std::string& prefix, uint32_t n);

// Declares pass `name`, copying texels into surface.displacement / surface.normal;
// returns the surface with their new versions.
SurfaceImages add_surface_copy_pass(graph::Graph& g, const std::string& name, const SurfaceTexels& texels,
                                    SurfaceImages surface, uint32_t n);

} // namespace snell::passes
