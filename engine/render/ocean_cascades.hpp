#pragma once
// Cascades of the FFT ocean: several patches whose sizes are not multiples of
// each other (ratio phi^2, irrational, so their repeats never line up), each
// carrying its own band of wavenumbers so the sum has the spectrum's energy
// once: cascade i keeps [cut(i-1), cut(i)), cut(i) = (N/4) * 2 pi / L_i (half
// its Nyquist), the last keeps everything it resolves.
#include "engine/render/ocean.hpp"

#include <vector>

namespace snell::render {

constexpr double kCascadeRatio = 2.6180339887498949;  // L_i / L_{i+1} = phi^2

struct CascadePlan {
  water::OceanParams params;  // patch_m and seed per cascade
  OceanBand band;
};

// count in 1..4; a single cascade is the plain patch with the whole band.
std::vector<CascadePlan> plan_cascades(const water::OceanParams& base, int count);

} // namespace snell::render
