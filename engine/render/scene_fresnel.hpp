#pragma once
// The scene's techniques.fresnel as the passes take it.
#include "engine/scene/scene.hpp"
#include "passes/fresnel_choice.hpp"

namespace snell::render {

inline passes::FresnelChoice scene_fresnel(const scene::Techniques& tq) {
  using M = passes::FresnelChoice::Model;
  passes::FresnelChoice f;
  f.model = tq.fresnel == scene::Techniques::Fresnel::Exact ? M::Exact
            : tq.fresnel == scene::Techniques::Fresnel::Cg  ? M::Cg
                                                            : M::Schlick;
  f.cg_bias = float(tq.cg_bias);
  f.cg_scale = float(tq.cg_scale);
  f.cg_power = float(tq.cg_power);
  return f;
}

} // namespace snell::render
