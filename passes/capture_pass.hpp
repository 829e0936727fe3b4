#pragma once
// capture (transfer): copies the HDR radiance into a host-readable buffer for
// headless frame capture. Reads hdr; writes the imported readback buffer.
#include "passes/scene_inputs.hpp"

namespace snell::passes {

// The buffer must hold width * height RGBA32F texels.
graph::BufferHandle add_capture_pass(graph::Graph& g, graph::ImageHandle hdr, graph::BufferHandle readback,
                                     uint32_t width, uint32_t height);

} // namespace snell::passes
