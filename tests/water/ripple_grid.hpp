#pragma once
// The ripple tests' grid (tests/water/test_ripples.cpp, tests/render/
// ripples_gpu_test.cpp): n x n cells of 0.25 m (the scenes' default
// spacing), c = 2 m/s.
#include "water/ripples.hpp"

namespace snell::test {

inline water::RippleParams ripple_grid(int n, double damping = 0, int sponge = 0) {
  water::RippleParams p;
  p.n = n;
  p.size_m = n * 0.25;
  p.speed_mps = 2.0;
  p.damping = damping;
  p.sponge_cells = sponge;
  return p;
}

} // namespace snell::test
