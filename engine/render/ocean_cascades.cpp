#include "engine/render/ocean_cascades.hpp"
#include "engine/core/error.hpp"
#include "water/constants.hpp"

#include <cmath>

namespace snell::render {

std::vector<CascadePlan> plan_cascades(const water::OceanParams& base, int count) {
  if (count < 1 || count > 4) bad_input("water.cascades = {} is out of range 1..4", count);
  std::vector<CascadePlan> out;
  double k_lo = 0;
  for (int i = 0; i < count; ++i) {
    CascadePlan c;
    c.params = base;
    c.params.patch_m = base.patch_m / std::pow(kCascadeRatio, i);
    c.params.seed = base.seed + 7919u * uint32_t(i);  // independent phases per cascade
    c.params.loop_period_s = 0;                        // each picks its own loop
    c.band.k_min = k_lo;
    if (i + 1 < count) c.band.k_max = (base.resolution / 4.0) * water::kTwoPi / c.params.patch_m;
    if (count > 1) c.band.suffix = "_c" + std::to_string(i);
    k_lo = c.band.k_max;
    out.push_back(c);
  }
  return out;
}

} // namespace snell::render
