// ObjectsModule::move_to (objects_module.hpp): objects.N.motion, translation only.
#include "engine/render/objects_module.hpp"
#include "engine/scene/motion.hpp"

namespace snell::render {

void ObjectsModule::move_to(double t) {
  if (moving_.empty()) return;
  std::vector<glm::dvec3> offset(motions_.size(), glm::dvec3(0.0));
  for (const uint32_t o : moving_) offset[o] = scene::motion_offset(motions_[o], t);
  // Only the model matrices' translations move: rewrite those in the host-visible objects buffer.
  auto* entries = static_cast<gpu::ObjectGpu*>(objects_.mapped());
  for (size_t i = 0; i < base_translation_.size(); ++i) {
    const glm::dvec3 at = base_translation_[i] + offset[gpu_owner_[i]];  // in double, then rounded once
    entries[i].model[3] = glm::vec4(glm::vec3(at), 1.0f);
  }
  for (size_t i = 0; i < opaque_draws_.size(); ++i)
    opaque_centres_[i] = opaque_centres_base_[i] + offset[opaque_draws_[i].owner];
  for (size_t i = 0; i < blend_draws_.size(); ++i)
    blend_centres_[i] = blend_centres_base_[i] + offset[blend_draws_[i].owner];
}

} // namespace snell::render
