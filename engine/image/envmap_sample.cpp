#include "engine/image/envmap_sample.hpp"

#include "engine/image/envmap_dirs.hpp"

#include <algorithm>
#include <cmath>

namespace snell::image {

glm::dvec2 envmap_pixel_position(const EnvMap& env, const glm::dvec3& dir) {
  const PixelWindow w = pixel_window(int(env.image.width), int(env.image.height));
  return env.layout == EnvMap::Layout::Cube ? cube_pixel_from_direction(w, dir) : latlong_pixel_from_direction(w, dir);
}

glm::vec4 sample_envmap_nearest(const EnvMap& env, const glm::dvec3& dir) {
  const FloatImage& im = env.image;
  if (im.empty()) return glm::vec4(0.0f);
  const glm::dvec2 p = envmap_pixel_position(env, dir);
  const auto x = uint32_t(std::clamp(std::lround(p.x), 0l, long(im.width) - 1));
  const auto y = uint32_t(std::clamp(std::lround(p.y), 0l, long(im.height) - 1));
  glm::vec4 c(0.0f, 0.0f, 0.0f, 1.0f);
  for (uint32_t i = 0; i < std::min(im.channels, 4u); ++i) c[int(i)] = im.at(x, y, i);
  return c;
}

} // namespace snell::image
