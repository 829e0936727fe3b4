// ObjectsModule::move_to (objects_module.hpp): objects.N.motion, translation only.
#include "engine/render/objects_module.hpp"
#include "engine/scene/motion.hpp"

#include <cstring>

namespace snell::render {

void ObjectsModule::move_to(double t) {
  if (moving_.empty()) return;
  std::vector<glm::dvec3> offset(motions_.size(), glm::dvec3(0.0));
  for (const uint32_t o : moving_) offset[o] = scene::motion_offset(motions_[o], t);
  std::vector<gpu::ObjectGpu> moved = gpu_;
  for (size_t i = 0; i < moved.size(); ++i) {
    const glm::dvec3 at = glm::dvec3(gpu_[i].model[3]) + offset[gpu_owner_[i]];  // in double, then rounded once
    moved[i].model[3] = glm::vec4(glm::vec3(at), 1.0f);
  }
  std::memcpy(objects_.mapped(), moved.data(), moved.size() * sizeof(moved[0]));
  for (size_t i = 0; i < opaque_draws_.size(); ++i)
    opaque_centres_[i] = opaque_centres_base_[i] + offset[opaque_draws_[i].owner];
  for (size_t i = 0; i < blend_draws_.size(); ++i)
    blend_centres_[i] = blend_centres_base_[i] + offset[blend_draws_[i].owner];
}

} // namespace snell::render
