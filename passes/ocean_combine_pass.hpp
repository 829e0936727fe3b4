#pragma once
// ocean_combine (compute): unpacks the inverse-FFT'd ocean fields (a buffer of
// 2 layers of n x n vec4, packing of ocean_spectrum) into the surface images:
// displacement (dx, h, dz, 0) and normal (nx, ny, nz, Jacobian), both n x n
// RGBA32F, through texel buffers and ocean_combine_copy
// (passes/surface_copy_pass.hpp).
#include "engine/graph/graph.hpp"
#include "engine/vk/pipeline.hpp"
#include "passes/water_waves_pass.hpp"

#include <string>

namespace snell::passes {

class OceanCombinePass {
public:
  explicit OceanCombinePass(const vk::Context& ctx);
  // size_m / centre are copied into the result (see SurfaceImages).
  SurfaceImages add(graph::Graph& g, graph::BufferHandle fields, uint32_t n, double size_m, glm::dvec2 centre,
                    const std::string& suffix = "") const;  // suffix names cascades

private:
  vk::Pipeline pipeline_;
  const vk::Context& ctx_;
};

} // namespace snell::passes
