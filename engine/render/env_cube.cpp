#include "engine/render/env_cube.hpp"
#include "engine/image/envmap_sample.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace snell::render {

glm::dvec3 vulkan_cube_direction(uint32_t face, double s, double t) {
  const double sc = 2 * s - 1, tc = 2 * t - 1;
  switch (face) {
    case 0: return {1, -tc, -sc};
    case 1: return {-1, -tc, sc};
    case 2: return {sc, 1, tc};
    case 3: return {sc, -1, -tc};
    case 4: return {sc, -tc, 1};
    default: return {-sc, -tc, -1};
  }
}

glm::dvec4 sample_envmap_bilinear(const image::EnvMap& env, const glm::dvec3& dir) {
  const auto& img = env.image;
  const glm::dvec2 p = image::envmap_pixel_position(env, dir);  // pixel centres at integers
  const int w = int(img.width), h = int(img.height);
  int y_lo = 0, y_hi = h - 1;
  if (env.layout == image::EnvMap::Layout::Cube) {
    const int face_px = w;
    const int face = std::clamp(int(std::floor((p.y + 0.5) / face_px)), 0, 5);
    y_lo = face * face_px;
    y_hi = y_lo + face_px - 1;
  }
  const double fx = std::floor(p.x), fy = std::floor(p.y);
  const double ax = p.x - fx, ay = p.y - fy;
  auto fetch = [&](int x, int y) {
    if (env.layout == image::EnvMap::Layout::LatLong) x = ((x % w) + w) % w;
    else x = std::clamp(x, 0, w - 1);
    y = std::clamp(y, y_lo, y_hi);
    const float* px = img.pixel(uint32_t(x), uint32_t(y));
    return glm::dvec4(px[0], px[1], px[2], px[3]);
  };
  const int x0 = int(fx), y0 = int(fy);
  return (fetch(x0, y0) * (1 - ax) + fetch(x0 + 1, y0) * ax) * (1 - ay) +
         (fetch(x0, y0 + 1) * (1 - ax) + fetch(x0 + 1, y0 + 1) * ax) * ay;
}

uint32_t cube_size_for(const image::EnvMap& env) {
  uint32_t s = env.layout == image::EnvMap::Layout::Cube ? env.image.width : env.image.width / 4;
  return std::clamp<uint32_t>(s, 16, 2048);
}

CubeFaces cube_from_radiance(uint32_t size, const std::function<glm::dvec3(const glm::dvec3&)>& radiance) {
  CubeFaces c;
  c.size = size;
  c.rgba.resize(size_t(6) * size * size * 4);
  for (uint32_t f = 0; f < 6; ++f)
    for (uint32_t y = 0; y < size; ++y)
      for (uint32_t x = 0; x < size; ++x) {
        glm::dvec3 d = glm::normalize(vulkan_cube_direction(f, (x + 0.5) / size, (y + 0.5) / size));
        glm::dvec3 r = radiance(d);
        float* out = c.rgba.data() + ((size_t(f) * size + y) * size + x) * 4;
        out[0] = float(r.x);
        out[1] = float(r.y);
        out[2] = float(r.z);
        out[3] = 1.0f;
      }
  return c;
}

glm::dvec3 upper_hemisphere_mean(const CubeFaces& c) {
  glm::dvec3 sum(0);
  double wsum = 0;
  for (uint32_t f = 0; f < 6; ++f)
    for (uint32_t y = 0; y < c.size; ++y)
      for (uint32_t x = 0; x < c.size; ++x) {
        glm::dvec3 d = vulkan_cube_direction(f, (x + 0.5) / c.size, (y + 0.5) / c.size);
        double len = glm::length(d);
        if (d.y / len <= 0) continue;
        double w = 1.0 / (len * len * len);  // texel solid angle on a unit cube face
        const float* t = c.texel(f, x, y);
        sum += w * glm::dvec3(t[0], t[1], t[2]);
        wsum += w;
      }
  return wsum > 0 ? sum / wsum : glm::dvec3(0);
}

} // namespace snell::render
