#include "engine/render/env_param.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "engine/core/error.hpp"

namespace snell::render {
namespace {


// The direction a paraboloid layer (seen from +Z for layer 0) holds at (a, b)
// in [-1, 1]^2, a^2 + b^2 <= 1: (2a, 2b, 1 - a^2 - b^2) / (1 + a^2 + b^2).
glm::dvec3 paraboloid_dir(double a, double b) {
  const double r2 = a * a + b * b;
  return glm::dvec3(2 * a, 2 * b, 1 - r2) / (1 + r2);
}

// (a, b) pulled into the unit disk.
glm::dvec2 into_disk(glm::dvec2 p) {
  const double r = glm::length(p);
  return r > 1 ? p / r : p;
}

} // namespace

EnvUv env_uv(EnvParam p, const glm::dvec3& d) {
  switch (p) {
    case EnvParam::Sphere: {
      const double m = 2 * std::sqrt(d.x * d.x + d.y * d.y + (d.z + 1) * (d.z + 1));
      if (m < 1e-300) return {0, {1.0, 0.5}};  // -Z: any point of the rim
      return {0, {d.x / m + 0.5, d.y / m + 0.5}};
    }
    case EnvParam::DualParaboloid:
      if (d.z >= 0) return {0, {(d.x / (1 + d.z) + 1) / 2, (d.y / (1 + d.z) + 1) / 2}};
      return {1, {(-d.x / (1 - d.z) + 1) / 2, (d.y / (1 - d.z) + 1) / 2}};
    case EnvParam::LatLong:
      return {0, {std::atan2(d.x, d.z) / (2 * std::numbers::pi) + 0.5, std::acos(std::clamp(d.y, -1.0, 1.0)) / std::numbers::pi}};
    case EnvParam::Cube: break;
  }
  fail(ErrorKind::Internal, "env_uv: no map for parameterization '{}'", to_string(p));
}

glm::dvec3 env_dir(EnvParam p, const EnvUv& at) {
  switch (p) {
    case EnvParam::Sphere: {
      // The sphere's normal n at (2u - 1, 2v - 1) reflects the view (0, 0, 1):
      // d = 2 n_z n - (0, 0, 1).
      const glm::dvec2 q = into_disk(2.0 * at.uv - 1.0);
      const double nz = std::sqrt(std::max(0.0, 1 - glm::dot(q, q)));
      return glm::dvec3(2 * nz * q.x, 2 * nz * q.y, 2 * nz * nz - 1);
    }
    case EnvParam::DualParaboloid: {
      const glm::dvec2 q = into_disk(2.0 * at.uv - 1.0);
      const glm::dvec3 d = paraboloid_dir(q.x, q.y);
      return at.layer == 0 ? d : glm::dvec3(-d.x, d.y, -d.z);
    }
    case EnvParam::LatLong: {
      const double phi = (at.uv.x - 0.5) * 2 * std::numbers::pi, theta = std::clamp(at.uv.y, 0.0, 1.0) * std::numbers::pi;
      return {std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)};
    }
    case EnvParam::Cube: break;
  }
  fail(ErrorKind::Internal, "env_dir: no map for parameterization '{}'", to_string(p));
}

glm::dvec2 env_image_uv(EnvParam p, const EnvUv& at) {
  return p == EnvParam::DualParaboloid ? glm::dvec2((at.uv.x + at.layer) / 2, at.uv.y) : at.uv;
}

EnvUv env_uv_of_image(EnvParam p, const glm::dvec2& uv) {
  if (p != EnvParam::DualParaboloid) return {0, uv};
  const uint32_t layer = uv.x < 0.5 ? 0 : 1;
  return {layer, {2 * uv.x - layer, uv.y}};
}

glm::uvec2 env_param_extent(EnvParam p, uint64_t budget_bytes) {
  const double texels = double(budget_bytes) / 16.0;
  switch (p) {
    case EnvParam::Sphere: {
      const uint32_t s = std::max(8u, uint32_t(std::sqrt(texels)));
      return {s, s};
    }
    case EnvParam::DualParaboloid:
    case EnvParam::LatLong: {
      const uint32_t h = std::max(8u, uint32_t(std::sqrt(texels / 2)));
      return {2 * h, h};
    }
    case EnvParam::Cube: {  // the face: six of them
      const uint32_t s = std::max(8u, uint32_t(std::sqrt(texels / 6)));
      return {s, s};
    }
  }
  fail(ErrorKind::Internal, "env_param_extent: no map for parameterization '{}'", to_string(p));
}

EnvParamMap build_env_param_map(EnvParam p, uint64_t budget_bytes,
                                const std::function<glm::dvec3(const glm::dvec3&)>& radiance) {
  const glm::uvec2 e = env_param_extent(p, budget_bytes);
  EnvParamMap m;
  m.param = p;
  m.width = e.x;
  m.height = e.y;
  m.rgba.resize(size_t(m.width) * m.height * 4);
  for (uint32_t y = 0; y < m.height; ++y)
    for (uint32_t x = 0; x < m.width; ++x) {
      const EnvUv at = env_uv_of_image(p, {(x + 0.5) / m.width, (y + 0.5) / m.height});
      const glm::dvec3 r = radiance(glm::normalize(env_dir(p, at)));
      float* out = m.rgba.data() + (size_t(y) * m.width + x) * 4;
      out[0] = float(r.x);
      out[1] = float(r.y);
      out[2] = float(r.z);
      out[3] = 1.0f;
    }
  return m;
}

glm::dvec3 sample_env_param_bilinear(const EnvParamMap& m, const glm::dvec3& dir) {
  const glm::dvec2 uv = env_image_uv(m.param, env_uv(m.param, glm::normalize(dir)));
  const bool wrap = m.param == EnvParam::LatLong;
  const double fx = uv.x * m.width - 0.5, fy = uv.y * m.height - 0.5;
  const double x0 = std::floor(fx), y0 = std::floor(fy), ax = fx - x0, ay = fy - y0;
  auto col = [&](double x) {
    const int64_t i = int64_t(x), w = m.width;
    return uint32_t(wrap ? ((i % w) + w) % w : std::clamp<int64_t>(i, 0, w - 1));
  };
  auto row = [&](double y) { return uint32_t(std::clamp<int64_t>(int64_t(y), 0, int64_t(m.height) - 1)); };
  auto at_texel = [&](double x, double y) {
    const float* t = m.texel(col(x), row(y));
    return glm::dvec3(t[0], t[1], t[2]);
  };
  return (1 - ay) * ((1 - ax) * at_texel(x0, y0) + ax * at_texel(x0 + 1, y0)) +
         ay * ((1 - ax) * at_texel(x0, y0 + 1) + ax * at_texel(x0 + 1, y0 + 1));
}

} // namespace snell::render
