#pragma once
// Helpers shared by the ocean GPU tests.
#include "engine/render/ocean.hpp"
#include "water/ocean_reference.hpp"

#include <cmath>
#include <vector>

namespace snell::test {

// sqrt(sum (gpu - ref)^2 / sum (ref - offset)^2): relative RMS of the error,
// normalised by the RMS of the reference's deviation from `offset`.
inline double relative_rms(const std::vector<float>& gpu, const std::vector<double>& ref, double offset = 0.0) {
  double e = 0, r = 0;
  for (size_t i = 0; i < ref.size(); ++i) {
    e += (gpu[i] - ref[i]) * (gpu[i] - ref[i]);
    r += (ref[i] - offset) * (ref[i] - offset);
  }
  return r > 0 ? std::sqrt(e / r) : std::sqrt(e);
}

inline double max_abs_diff(const std::vector<float>& a, const std::vector<float>& b) {
  double m = 0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, double(std::fabs(a[i] - b[i])));
  return m;
}

inline double max_abs(const std::vector<float>& a) {
  double m = 0;
  for (float v : a) m = std::max(m, double(std::fabs(v)));
  return m;
}

inline double measured_hs(const std::vector<float>& h) {
  double mean = 0, sq = 0;
  for (float v : h) mean += v;
  mean /= double(h.size());
  for (float v : h) sq += (v - mean) * (v - mean);
  return 4.0 * std::sqrt(sq / double(h.size()));
}

inline bool all_finite(const render::OceanSurface& s) {
  for (auto* v : {&s.dx, &s.height, &s.dz, &s.nx, &s.ny, &s.nz, &s.jacobian})
    for (float x : *v)
      if (!std::isfinite(x)) return false;
  return true;
}

} // namespace snell::test
