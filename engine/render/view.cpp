#include "engine/render/view.hpp"

#include <glm/matrix.hpp>

namespace snell::render {

gpu::ViewUniforms make_view_uniforms(const View& v) {
  gpu::ViewUniforms u{};
  u.view_proj = glm::mat4(v.camera.view_proj);
  u.inv_view_proj = glm::mat4(glm::inverse(v.camera.view_proj));
  u.camera_pos = glm::vec4(glm::vec3(v.camera.position), v.may_see_underside ? 1.0f : 0.0f);
  u.viewport = glm::vec4(float(v.width), float(v.height), 1.0f / float(v.width), 1.0f / float(v.height));
  u.flags = glm::vec4(v.under_water ? 1.0f : 0.0f, 0.0f, 0.0f, 0.0f);
  u.grid = v.grid;
  return u;
}

} // namespace snell::render
