#pragma once
// Fills FrameUniforms (shaders/shared/frame.h) from the scene and the frame's layout.
#include "engine/render/camera.hpp"
#include "shaders/shared/frame.h"

#include <glm/vec2.hpp>
#include <vector>

namespace snell::render {

struct FrameLayout {
  uint32_t width = 0, height = 0;
  glm::dvec3 env_mean{0};         // mean upper-hemisphere radiance of the environment
  struct Cascade {
    double size_m = 0;            // side of the surface images
    glm::dvec2 centre{0};         // world (x, z) of their centre
    bool tiles = false;           // FFT patches repeat; sines/Gerstner images fade at their edge
  };
  std::vector<Cascade> cascades;  // at most SNELL_MAX_CASCADES; empty when no water is drawn
  bool has_water = false;
  bool may_see_underside = false; // the camera is below the highest crest the waves can reach
  gpu::ProjectedGrid grid{};      // water/projected_grid.hpp to_gpu()
};

gpu::FrameUniforms make_frame_uniforms(const scene::Scene& s, const FrameLayout& l);

} // namespace snell::render
