#pragma once
// Fills FrameUniforms (shaders/shared/frame.h), the scene's constants for
// every view, from the scene and the frame's layout (the camera's part is
// engine/render/view.hpp).
#include "engine/scene/scene.hpp"
#include "shaders/shared/frame.h"

#include <glm/vec2.hpp>
#include <vector>

namespace snell::render {

struct FrameLayout {
  glm::dvec3 env_mean{0};         // mean upper-hemisphere radiance of the environment
  struct Cascade {
    double size_m = 0;            // side of the surface images
    glm::dvec2 centre{0};         // world (x, z) of their centre
    bool tiles = false;           // FFT patches repeat; sines/Gerstner images fade at their edge
  };
  std::vector<Cascade> cascades;  // at most SNELL_MAX_CASCADES; empty when no water is drawn
  bool has_water = false;
};

gpu::FrameUniforms make_frame_uniforms(const scene::Scene& s, const FrameLayout& l);

} // namespace snell::render
