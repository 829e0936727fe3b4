#pragma once
// A View: one camera's look at the scene, its viewport and what is projected
// for it (the water grid), kept apart from the scene's per-frame constants.
// Passes that draw or project for a camera take its passes::ViewInputs; the
// reflections issue draws the same scene from cube-face and mirrored views.
#include "engine/render/camera.hpp"
#include "shaders/shared/view.h"

#include <cstdint>

namespace snell::render {

struct View {
  CameraMatrices camera;
  uint32_t width = 0, height = 0;   // viewport (px)
  bool may_see_underside = false;   // the camera is below the highest crest the waves can reach
  bool under_water = false;         // the camera is below the mean water plane of a scene with water
  gpu::ProjectedGrid grid{};        // water/projected_grid.hpp to_gpu(); zero when no water is drawn
};

gpu::ViewUniforms make_view_uniforms(const View& v);

} // namespace snell::render
