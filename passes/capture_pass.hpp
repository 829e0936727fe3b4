#pragma once
// capture (transfer): copies the HDR radiance into a host-readable buffer for
// headless frame capture. Reads hdr; writes the imported readback buffer.
#include "passes/scene_inputs.hpp"

namespace snell::passes {

// The buffer must hold width * height RGBA32F texels.
graph::BufferHandle add_capture_pass(graph::Graph& g, graph::ImageHandle hdr, graph::BufferHandle readback,
                                     uint32_t width, uint32_t height);

// capture_depth (transfer): the single-sample scene depth (D32, reversed Z)
// into a buffer of width * height floats.
graph::BufferHandle add_depth_capture_pass(graph::Graph& g, graph::ImageHandle depth, graph::BufferHandle readback,
                                           uint32_t width, uint32_t height);

} // namespace snell::passes
