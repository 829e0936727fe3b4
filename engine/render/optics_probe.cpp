#include "engine/render/optics_probe.hpp"
#include "engine/core/error.hpp"
#include "engine/render/probe_dispatch.hpp"
#include "shaders/optics_probe.comp.spv.h"

#include <cmath>

#include <glm/vec4.hpp>

namespace snell::render {

std::vector<OpticsResult> probe_optics(const vk::Context& ctx, const std::vector<OpticsCase>& cases) {
  std::vector<glm::vec4> packed;
  for (const OpticsCase& c : cases) {
    if (!(c.cos_i >= 0 && c.cos_i <= 1) || !std::isfinite(c.eta) || !(c.eta > 0))
      fail(ErrorKind::Internal, "probe_optics: cos_i = {} or eta = {} out of range", c.cos_i, c.eta);
    packed.emplace_back(float(c.cos_i), float(c.eta), float(c.f0), float(std::sqrt(1.0 - c.cos_i * c.cos_i)));
  }
  std::vector<OpticsResult> results;
  for (const glm::vec4& v : dispatch_probe(ctx, "optics_probe", snell_spv_optics_probe_comp, packed))
    results.push_back({v.x, v.y, {v.z, v.w}});
  return results;
}

} // namespace snell::render
