#pragma once
// Fills FrameUniforms (shaders/shared/frame.h) from the scene and the frame's layout.
#include "engine/render/camera.hpp"
#include "shaders/shared/frame.h"

#include <glm/vec2.hpp>

namespace snell::render {

struct FrameLayout {
  uint32_t width = 0, height = 0;
  glm::dvec3 env_mean{0};         // mean upper-hemisphere radiance of the environment
  double surface_size_m = 0;      // side of the water surface images
  glm::dvec2 surface_centre{0};
  bool surface_tiles = false;     // FFT patches repeat; sines/Gerstner images fade at their edge
  bool has_water = false;
  gpu::ProjectedGrid grid{};      // water/projected_grid.hpp to_gpu()
};

gpu::FrameUniforms make_frame_uniforms(const scene::Scene& s, const FrameLayout& l);

} // namespace snell::render
