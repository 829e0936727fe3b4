#include "engine/render/water_views.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/graph_import.hpp"
#include "engine/render/mirror.hpp"
#include "engine/render/objects_module.hpp"
#include "passes/render_targets.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace snell::render {

WaterView::WaterView(const vk::Context& ctx, const scene::Scene& scene, WaterViewKind kind)
    : kind_(kind),
      view_uniforms_(ctx, sizeof(gpu::ViewUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::MemoryUse::Upload,
                     kind == WaterViewKind::Reflection ? "water_reflection_view" : "water_refraction_view"),
      height_m_(scene.water.height_m),
      resolution_(kind == WaterViewKind::Reflection ? scene.water.reflection_resolution
                                                    : scene.water.refraction_resolution) {}

View WaterView::sized(const View& main) const {
  View m;
  m.camera = main.camera;
  m.width = std::max(1u, uint32_t(std::lround(main.width * resolution_)));
  m.height = std::max(1u, uint32_t(std::lround(main.height * resolution_)));
  return m;
}

std::optional<View> WaterView::view_for(const View& main) const {
  View m = sized(main);
  const auto cam = kind_ == WaterViewKind::Reflection ? mirrored_camera(main.camera, Plane{{0, 1, 0}, height_m_})
                                                      : clipped_camera(main.camera, Plane{{0, -1, 0}, -height_m_});
  if (!cam) return std::nullopt;
  m.camera = *cam;
  return m;
}

graph::ImageHandle WaterView::add(graph::Graph& g, const passes::SceneInputs& in, const ObjectsModule& objects,
                                  const passes::ObjectInputs& inputs, const View& main) const {
  const bool reflection = kind_ == WaterViewKind::Reflection;
  const auto view = view_for(main);
  const View m = view ? *view : sized(main);  // with none, the target is only cleared
  const auto u = make_view_uniforms(m);
  std::memcpy(view_uniforms_.mapped(), &u, sizeof(u));
  const std::string name = reflection ? "water_reflection" : "water_refraction";
  const passes::ViewInputs vin{import_owned(g, name + "_view", view_uniforms_, kHostWritten, {}), m.width, m.height,
                               reflection};
  return objects.add_water_view(kind_, g, in, vin, m.camera, inputs, view.has_value());
}

} // namespace snell::render
