#include "engine/render/ibl.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace snell::render {
namespace {

// Real spherical harmonics Y_lm, l <= 2 (Ramamoorthi & Hanrahan 2001, eq. 3).
std::array<double, 9> sh_basis(const glm::dvec3& d) {
  return {0.282095,
          0.488603 * d.y, 0.488603 * d.z, 0.488603 * d.x,
          1.092548 * d.x * d.y, 1.092548 * d.y * d.z, 0.315392 * (3.0 * d.z * d.z - 1.0),
          1.092548 * d.x * d.z, 0.546274 * (d.x * d.x - d.y * d.y)};
}

double radical_inverse(uint32_t i) {
  i = (i << 16u) | (i >> 16u);
  i = ((i & 0x55555555u) << 1u) | ((i & 0xAAAAAAAAu) >> 1u);
  i = ((i & 0x33333333u) << 2u) | ((i & 0xCCCCCCCCu) >> 2u);
  i = ((i & 0x0F0F0F0Fu) << 4u) | ((i & 0xF0F0F0F0u) >> 4u);
  i = ((i & 0x00FF00FFu) << 8u) | ((i & 0xFF00FF00u) >> 8u);
  return double(i) * 2.3283064365386963e-10;
}

// Smith height-correlated visibility V = G / (4 n.l n.v) for GGX (Heitz 2014).
double smith_visibility(double nl, double nv, double a) {
  const double a2 = a * a;
  const double gv = nl * std::sqrt(nv * nv * (1.0 - a2) + a2);
  const double gl = nv * std::sqrt(nl * nl * (1.0 - a2) + a2);
  return 0.5 / std::max(gv + gl, 1e-300);
}
} // namespace

Sh9 sh9_irradiance(const CubeFaces& cube) {
  // Radiance coefficients L_lm: each texel weighted by its solid angle.
  Sh9 l{};
  const uint32_t n = cube.size;
  for (uint32_t f = 0; f < 6; ++f)
    for (uint32_t y = 0; y < n; ++y)
      for (uint32_t x = 0; x < n; ++x) {
        const double s = (x + 0.5) / n, t = (y + 0.5) / n;
        const glm::dvec3 d = vulkan_cube_direction(f, s, t);
        const double len = glm::length(d);
        // Solid angle of the texel: (2/n)^2 on the face at distance 1, over len^3.
        const double w = (4.0 / (double(n) * n)) / (len * len * len);
        const auto y_lm = sh_basis(d / len);
        const float* p = cube.texel(f, x, y);
        const glm::dvec3 rad(p[0], p[1], p[2]);
        for (int i = 0; i < 9; ++i) l[i] += rad * (y_lm[i] * w);
      }
  // Convolution with the clamped cosine: A_0 = pi, A_1 = 2 pi / 3, A_2 = pi / 4.
  constexpr double pi = std::numbers::pi;
  const double a[9] = {pi, 2 * pi / 3, 2 * pi / 3, 2 * pi / 3, pi / 4, pi / 4, pi / 4, pi / 4, pi / 4};
  for (int i = 0; i < 9; ++i) l[i] *= a[i];
  return l;
}

glm::dvec3 eval_sh9(const Sh9& e, const glm::dvec3& n) {
  const auto y = sh_basis(glm::normalize(n));
  glm::dvec3 out(0.0);
  for (int i = 0; i < 9; ++i) out += e[i] * y[i];
  return out;
}

glm::dvec2 split_sum(double nv, double roughness, uint32_t samples) {
  nv = std::clamp(nv, 1e-4, 1.0);
  const double a = std::max(roughness * roughness, 1e-4);
  const glm::dvec3 v(std::sqrt(1.0 - nv * nv), 0.0, nv);  // n = +Z
  double sa = 0, sb = 0;
  for (uint32_t i = 0; i < samples; ++i) {
    // GGX importance sampling of h (pdf D(h) n.h), l = reflect(-v, h).
    const double u1 = (i + 0.5) / samples, u2 = radical_inverse(i);
    const double cos_h = std::sqrt((1.0 - u1) / (1.0 + (a * a - 1.0) * u1));
    const double sin_h = std::sqrt(std::max(0.0, 1.0 - cos_h * cos_h)), phi = 2.0 * std::numbers::pi * u2;
    const glm::dvec3 h(sin_h * std::cos(phi), sin_h * std::sin(phi), cos_h);
    const double vh = glm::dot(v, h);
    const glm::dvec3 l = 2.0 * vh * h - v;
    const double nl = l.z;
    if (nl <= 0.0 || vh <= 0.0) continue;
    // f cos / pdf = 4 V n.l (v.h) / (n.h) with pdf_l = D n.h / (4 v.h).
    const double g = 4.0 * smith_visibility(nl, nv, a) * nl * vh / cos_h;
    const double fc = std::pow(1.0 - vh, 5.0);
    sa += (1.0 - fc) * g;
    sb += fc * g;
  }
  return {sa / samples, sb / samples};
}

std::vector<float> brdf_table(uint32_t size, uint32_t samples) {
  std::vector<float> out(size_t(size) * size * 2);
  for (uint32_t r = 0; r < size; ++r)
    for (uint32_t c = 0; c < size; ++c) {
      const glm::dvec2 ab = split_sum((c + 0.5) / size, (r + 0.5) / size, samples);
      out[(size_t(r) * size + c) * 2] = float(ab.x);
      out[(size_t(r) * size + c) * 2 + 1] = float(ab.y);
    }
  return out;
}

} // namespace snell::render
