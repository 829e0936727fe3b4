#pragma once
// water_waves (compute): sum of sines or Gerstner waves into the surface
// images. Reads the wave buffer; writes displacement (dx, h, dz) and
// normal + Jacobian, both RGBA32F, resolution x resolution texels, as two
// transient texel buffers that water_waves_copy copies into the images
// (passes/surface_copy_pass.hpp).
#include "engine/vk/pipeline.hpp"
#include "passes/scene_inputs.hpp"

#include <glm/vec2.hpp>

namespace snell::passes {

struct SurfaceImages {
  graph::ImageHandle displacement;
  graph::ImageHandle normal;
  double size_m = 0;       // side of the square the images cover
  glm::dvec2 centre{0};    // world (x, z) of the image centre
  bool tiles = false;      // repeats with period size_m (FFT patch); else fades out at its edge
};

class WaterWavesPass {
public:
  // waves: the scene's wave count (0..SNELL_MAX_WAVES); gerstner: horizontal displacement too.
  WaterWavesPass(const vk::Context& ctx, uint32_t waves, bool gerstner);
  SurfaceImages add(graph::Graph& g, graph::BufferHandle waves, uint32_t resolution, double size_m,
                    glm::dvec2 centre) const;

private:
  vk::Pipeline pipeline_;
  const vk::Context& ctx_;
};

} // namespace snell::passes
