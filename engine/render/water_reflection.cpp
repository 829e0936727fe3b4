#include "engine/render/water_reflection.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/graph_import.hpp"
#include "engine/render/mirror.hpp"
#include "engine/render/objects_module.hpp"
#include "passes/render_targets.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace snell::render {

bool water_reflection_needed(const scene::Scene& s) {
  return s.water.enabled && s.water.reflection_enabled && !s.objects.empty();
}

WaterReflection::WaterReflection(const vk::Context& ctx, const scene::Scene& scene)
    : view_uniforms_(ctx, sizeof(gpu::ViewUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::MemoryUse::Upload,
                     "water_reflection_view"),
      height_m_(scene.water.height_m), resolution_(scene.water.reflection_resolution) {}

View WaterReflection::sized(const View& view) const {
  View m;
  m.camera = view.camera;
  m.width = std::max(1u, uint32_t(std::lround(view.width * resolution_)));
  m.height = std::max(1u, uint32_t(std::lround(view.height * resolution_)));
  return m;
}

std::optional<View> WaterReflection::mirrored_view(const View& view) const {
  View m = sized(view);
  const auto cam = mirrored_camera(view.camera, Plane{{0, 1, 0}, height_m_});
  if (!cam) return std::nullopt;
  m.camera = *cam;
  return m;
}

graph::ImageHandle WaterReflection::add(graph::Graph& g, const passes::SceneInputs& in, const ObjectsModule& objects,
                                        const passes::ObjectInputs& inputs, const View& view) const {
  const auto mirrored = mirrored_view(view);
  const View m = mirrored ? *mirrored : sized(view);  // with none, the target is only cleared
  const auto u = make_view_uniforms(m);
  std::memcpy(view_uniforms_.mapped(), &u, sizeof(u));
  const passes::ViewInputs vin{import_owned(g, "water_reflection_view", view_uniforms_, kHostWritten, {}), m.width,
                               m.height, true};
  const auto target = g.create_image("water_reflection", {kFormat, m.width, m.height});
  const auto depth = g.create_image("water_reflection_depth", {passes::kSceneDepthFormat, m.width, m.height});
  return objects.add_reflection(g, in, vin, m.camera.position, inputs, target, depth, mirrored.has_value());
}

} // namespace snell::render
