#pragma once
// The water's two off-screen views of the objects, each a pass that exists
// only when an object is on its side of the mean water plane (the objects
// module says: ObjectsModule::draws) and the scene has it switched on:
// - water_reflection: the objects seen from the camera mirrored in the plane
//   (mirror.hpp: the reflection matrix, an oblique near plane on the water so
//   that nothing under it leaks in, the winding flipped). Cleared to
//   transparent, so its alpha is the objects' coverage: the composite's
//   local.a in
//     (1 - F) refr + F (local.rgb local.a + (1 - local.a) (env + sun)),
//   stored premultiplied (rgb = local.rgb local.a).
// - water_refraction: the objects below the plane seen from the camera, its
//   near plane on the water so that nothing above leaks in; each pixel's
//   light as it reaches the surface: absorbed by Beer-Lambert over the water
//   it crossed (down from the surface to the object along the camera's ray,
//   plus its depth, the light's way down), with the water body's own light
//   over the rest of what it covers (SNELL_OUTPUT_UNDER_WATER). Cleared to
//   transparent and stored premultiplied, coverage in alpha: the composite's
//   refr = below.rgb + (1 - below.a) body.
// The water samples both at its own pixel, shifted by the surface slope
// (water.reflection.ripple, water.refraction.ripple). Blended objects are
// drawn over each, back to front (premultiplied: the alpha stays the
// coverage; <view>/objects_blend); alpha-to-coverage objects are drawn as a
// mask (one sample).
#include "engine/render/view.hpp"
#include "engine/scene/scene.hpp"
#include "engine/vk/memory.hpp"
#include "passes/objects_pass.hpp"

namespace snell::render {

class ObjectsModule;

enum class WaterViewKind { Reflection, Refraction };

class WaterView {
public:
  WaterView(const vk::Context& ctx, const scene::Scene& scene, WaterViewKind kind);

  // This view of `main` (the camera's view), at the resolution's fraction of
  // its size. Empty when the camera is under the water plane: neither view
  // applies from below.
  std::optional<View> view_for(const View& main) const;
  // Declares the pass for `main` and returns its target.
  graph::ImageHandle add(graph::Graph& g, const passes::SceneInputs& in, const ObjectsModule& objects,
                         const passes::ObjectInputs& inputs, const View& main) const;

private:
  View sized(const View& main) const;  // the main view's camera at this view's size
  WaterViewKind kind_;
  vk::Buffer view_uniforms_;
  double height_m_, resolution_;
};

} // namespace snell::render
