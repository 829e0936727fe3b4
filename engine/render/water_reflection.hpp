#pragma once
// The water's planar reflection: asked whether a scene needs it (water, at
// least one object, water.reflection.enabled), it declares water_reflection
// each frame, drawn by the objects technique from the camera mirrored in the
// mean water plane (mirror.hpp: the reflection matrix, an oblique near plane
// on the water so that nothing under it leaks in, the winding flipped).
// The target is cleared to transparent, so its alpha is the objects'
// coverage: the composite's local.a in
//   (1 - F) refr + F (local.rgb local.a + (1 - local.a) (env + sun)),
// stored premultiplied (rgb = local.rgb local.a). The water samples it at its
// own pixel, shifted by the surface slope (water.reflection.ripple).
// Blended objects are not in it.
#include "engine/render/view.hpp"
#include "engine/scene/scene.hpp"
#include "engine/vk/memory.hpp"
#include "passes/background_pass.hpp"
#include "passes/objects_pass.hpp"

namespace snell::render {

class ObjectsModule;

bool water_reflection_needed(const scene::Scene& s);

class WaterReflection {
public:
  static constexpr VkFormat kFormat = passes::BackgroundPass::kHdrFormat;  // the objects pipelines' colour format
  WaterReflection(const vk::Context& ctx, const scene::Scene& scene);

  // The reflection's view of `view` (main camera): mirrored, at the
  // resolution's fraction of its size. Empty when the camera is under the
  // water plane (the composite's upper side is then never seen from above).
  std::optional<View> mirrored_view(const View& view) const;
  // Declares water_reflection for `view` and returns its target.
  graph::ImageHandle add(graph::Graph& g, const passes::SceneInputs& in, const ObjectsModule& objects,
                         const passes::ObjectInputs& inputs, const View& view) const;

private:
  View sized(const View& view) const;  // the main view's camera at the reflection's size
  vk::Buffer view_uniforms_;
  double height_m_, resolution_;
};

} // namespace snell::render
