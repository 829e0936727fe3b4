#pragma once
// Test-only reference: the GGX specular lobe's directional albedo, split as
// the split sum's (A, B) with Fc = (1 - v.h)^5, by a midpoint quadrature over
// the hemisphere of light directions. Written from the definitions (GGX D,
// Smith height-correlated visibility, Heitz 2014), sharing no code with
// engine/render/ibl.cpp or the shaders.
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <numbers>

namespace snell::test {

inline glm::dvec2 ggx_lobe_albedo(double nv, double roughness, int nt = 1200, int np = 600) {
  constexpr double kPi = std::numbers::pi;
  const double a = roughness * roughness, a2 = a * a;
  const glm::dvec3 v(std::sqrt(1 - nv * nv), 0, nv);
  double sa = 0, sb = 0;
  for (int i = 0; i < nt; ++i) {
    const double th = (i + 0.5) * (kPi / 2) / nt;
    for (int j = 0; j < np; ++j) {
      const double ph = (j + 0.5) * kPi / np;  // symmetric in phi: [0, pi], doubled
      const glm::dvec3 l(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      const glm::dvec3 h = glm::normalize(l + v);
      const double nh = h.z, nl = l.z, vh = glm::dot(v, h);
      const double dd = nh * nh * (a2 - 1) + 1, d = a2 / (kPi * dd * dd);
      const double lv = nl * std::sqrt(nv * nv * (1 - a2) + a2), ll = nv * std::sqrt(nl * nl * (1 - a2) + a2);
      const double vis = 0.5 / (lv + ll);
      const double w = d * vis * nl * std::sin(th) * (kPi / 2 / nt) * (kPi / np) * 2;
      const double fc = std::pow(1 - vh, 5);
      sa += w * (1 - fc);
      sb += w * fc;
    }
  }
  return {sa, sb};
}

// A GGX half vector in the frame of its normal (z = n.h) for the stratum
// (u1, u2) in [0, 1)^2, drawn with density D(h) (n.h): tan^2 theta =
// alpha^2 u1 / (1 - u1), phi = 2 pi u2 (Walter et al. 2007, eq. 35-36).
inline glm::dvec3 ggx_half_vector(double u1, double u2, double alpha) {
  const double tan2 = alpha * alpha * u1 / (1 - u1), cos_t = 1 / std::sqrt(1 + tan2);
  const double sin_t = std::sqrt(1 - cos_t * cos_t), phi = 2 * std::numbers::pi * u2;
  return {sin_t * std::cos(phi), sin_t * std::sin(phi), cos_t};
}

} // namespace snell::test
