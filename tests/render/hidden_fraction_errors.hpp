#pragma once
// The blurred-lookup tests' tally (rough_mirror_gpu_test, frosted_glass_gpu_test):
// at each pixel the fraction of a lobe that an occluder hides, as the render
// gives it (got) and as a quadrature does (want), beside what a sharp lookup
// gives (0 or 1) and the environment alone (0); their RMSEs over the pixels.
#include <algorithm>
#include <cmath>

namespace snell::test {

struct HiddenFractionErrors {
  double blurred = 0, sharp = 0, environment = 0;  // sums of squares, then (finish) RMSEs
  int pixels = 0;
  void add(double got, double want, double sharp_lookup) {
    blurred += (got - want) * (got - want);
    sharp += (sharp_lookup - want) * (sharp_lookup - want);
    environment += want * want;
    ++pixels;
  }
  HiddenFractionErrors& finish() {
    const double n = std::max(pixels, 1);
    blurred = std::sqrt(blurred / n), sharp = std::sqrt(sharp / n), environment = std::sqrt(environment / n);
    return *this;
  }
};

} // namespace snell::test
