#include "engine/render/material_probe.hpp"
#include "engine/render/probe_dispatch.hpp"
#include "shaders/material_probe.comp.spv.h"

namespace snell::render {

std::vector<MaterialResult> probe_materials(const vk::Context& ctx, const std::vector<MaterialCase>& cases) {
  std::vector<glm::vec4> packed;
  for (const MaterialCase& c : cases) {
    packed.emplace_back(float(c.cos_i), float(c.n), float(c.k), float(c.alpha));
    packed.emplace_back(float(c.nh), float(c.nl), float(c.nv), float(c.f0));
  }
  std::vector<MaterialResult> out;
  for (const glm::vec4& v : dispatch_probe(ctx, "material_probe", snell_spv_material_probe_comp, packed, 2))
    out.push_back({v.x, v.y, v.z, v.w});
  return out;
}

} // namespace snell::render
