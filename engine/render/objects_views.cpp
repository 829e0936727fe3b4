// The objects module's passes over the camera's frame beyond its opaque and
// blended ones (objects_module.hpp): the glass looking through to what is
// drawn behind it (techniques.screen_refraction) and the planar mirrors'
// views (techniques.planar_mirrors).
#include "engine/render/objects_module.hpp"
#include "engine/core/error.hpp"
#include "engine/objects/blend_order.hpp"
#include "engine/render/external_states.hpp"
#include "engine/render/graph_import.hpp"
#include "engine/render/screen_bounds.hpp"

#include <cstring>
#include <tuple>

#include <fmt/format.h>
#include <glm/geometric.hpp>

namespace snell::render {

ObjectsModule::Output ObjectsModule::add_screen_glass(graph::Graph& g, const passes::SceneInputs& in,
                                                      const passes::ViewInputs& view, const glm::dvec3& eye,
                                                      passes::ObjectInputs inputs, graph::ImageHandle hdr,
                                                      graph::ImageHandle depth) const {
  if (!screen_glass_pass_) fail(ErrorKind::Internal, "objects_glass: the objects were built without it");
  std::optional<graph::ImageHandle> front;  // rough glass: where it is, which its blur is cut at
  if (glass_front_pass_)
    front = glass_front_pass_->add_offscreen(g, "glass_front", in, view, inputs, rough_glass_draws_).hdr;
  const auto backdrop = backdrop_pass_->add(g, view, hdr, depth, front);
  inputs.backdrop = backdrop.backdrop;
  inputs.backdrop_blur = backdrop.blur, inputs.backdrop_distance = backdrop.distance;
  std::vector<passes::ObjectDraw> ordered;  // front to back, as add_opaque
  const auto order = objects::back_to_front(opaque_centres_, eye);
  for (auto it = order.rbegin(); it != order.rend(); ++it)
    if (is_screen_glass(opaque_draws_[*it])) ordered.push_back(opaque_draws_[*it]);
  const auto out = screen_glass_pass_->add(g, in, view, inputs, ordered, hdr, depth);
  return {out.hdr, out.depth, std::move(inputs)};
}

ObjectsModule::MirrorViews ObjectsModule::add_mirror_views(graph::Graph& g, const passes::SceneInputs& in,
                                                           const passes::ViewInputs& view, const View& main,
                                                           const passes::ObjectInputs& inputs,
                                                           const MirrorViewMore& more) const {
  MirrorViews out;
  for (size_t k = 0; k < mirrors_.size(); ++k) {
    const PlanarMirror& m = mirrors_[k];
    Plane front = m.plane;  // the side the camera is on
    if (glm::dot(front.normal, main.camera.position) < front.offset) front = Plane{-front.normal, -front.offset};
    const auto cam = mirrored_camera(main.camera, front);
    View mv = main;
    if (cam) mv.camera = *cam;
    const std::string name = fmt::format("mirror{}", k);
    passes::ViewInputs vin{import_owned(g, name + "_view_constants", m.uniforms, kHostWritten, {}), view.width,
                           view.height, true};
    // Its passes shade only within the mirror's bounds on the camera's screen.
    if (const auto r = screen_bounds(main.camera.view_proj, m.corners, view.width, view.height))
      vin.scissor = VkRect2D{{int32_t(r->x), int32_t(r->y)}, {r->width, r->height}};
    std::vector<passes::ObjectDraw> ordered;  // the other objects, front to back from the mirrored eye
    if (cam) {
      const auto order = objects::back_to_front(opaque_centres_, cam->position);
      for (auto it = order.rbegin(); it != order.rend(); ++it)
        if (water_view_draws_[*it].owner != m.owner) ordered.push_back(water_view_draws_[*it]);
    }
    const auto mask = mirror_mask_pass_->add(g, name, view, inputs, m.parts);
    auto seen = mirror_view_pass_->add_masked(g, name + "_view", in, vin, inputs, ordered, mask);
    if (cam) {
      const graph::NameScope scope(g, name);
      if (more) std::tie(seen.hdr, seen.depth) = more(vin, mv, seen.hdr, seen.depth);
      if (mirror_blend_pass_) {
        std::vector<passes::ObjectDraw> blended;  // back to front along the mirrored view
        for (const size_t i : objects::back_to_front_by_depth(blend_centres_, cam->position, cam->forward))
          blended.push_back(blend_draws_[i]);
        seen.hdr = mirror_blend_pass_->add(g, in, vin, inputs, blended, seen.hdr, seen.depth).hdr;
      }
    }
    // After `more`: the water projects its grid into mv.
    const auto u = make_view_uniforms(mv);
    std::memcpy(m.uniforms.mapped(), &u, sizeof(u));
    if (m.roughness > 0 && cam) {  // its view blurred, level by level, and the distances it shows
      const graph::NameScope scope(g, name);
      const auto blurred =
          mirror_blur_pass_->add(g, vin, seen.hdr, seen.depth, glm::vec4(glm::vec3(front.normal), float(front.offset)));
      out.views.push_back(blurred.color);
      out.distances.emplace_back(blurred.distance);
      continue;
    }
    out.views.push_back(seen.hdr);
    out.distances.emplace_back();
  }
  return out;
}

} // namespace snell::render
