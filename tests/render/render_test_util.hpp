#pragma once
// Helpers for the renderer tests: small scenes and image statistics.
#include "engine/image/float_image.hpp"
#include "engine/scene/scene.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace snell::test {

inline scene::Scene default_scene(int w, int h, std::vector<std::string> overrides = {}) {
  overrides.push_back("render.width=" + std::to_string(w));
  overrides.push_back("render.height=" + std::to_string(h));
  return scene::load_scene(SNELL_SOURCE_DIR "/scenes/default.json", overrides);
}

// The ray through pixel (x, y) of a w x h image for a camera at `eye` looking
// at `target` with `up_hint` and vertical field of view fov (deg): right-handed,
// row 0 at the top. Written out from the definitions, for references that must
// not use the renderer's camera_matrices.
inline glm::dvec3 pixel_ray(glm::dvec3 eye, glm::dvec3 target, glm::dvec3 up_hint, double fov_deg, int w, int h,
                            int x, int y) {
  const glm::dvec3 forward = glm::normalize(target - eye);
  const glm::dvec3 right = glm::normalize(glm::cross(forward, up_hint));
  const glm::dvec3 up = glm::cross(right, forward);
  const double t = std::tan(fov_deg * M_PI / 360.0), aspect = double(w) / h;
  const double sx = (2.0 * (x + 0.5) / w - 1.0) * t * aspect, sy = (1.0 - 2.0 * (y + 0.5) / h) * t;
  return glm::normalize(forward + sx * right + sy * up);
}

struct Stats {
  bool finite = true;
  double mean = 0, stddev = 0, min = 1e300, max = -1e300;
};

inline Stats rgb_stats(const image::FloatImage& img) {
  Stats s;
  double sum = 0, sum2 = 0;
  size_t n = 0;
  for (uint32_t y = 0; y < img.height; ++y)
    for (uint32_t x = 0; x < img.width; ++x)
      for (uint32_t c = 0; c < 3; ++c) {
        double v = img.at(x, y, c);
        if (!std::isfinite(v)) { s.finite = false; continue; }
        sum += v; sum2 += v * v; ++n;
        s.min = std::min(s.min, v); s.max = std::max(s.max, v);
      }
  s.mean = n ? sum / n : 0;
  s.stddev = n ? std::sqrt(std::max(sum2 / n - s.mean * s.mean, 0.0)) : 0;
  return s;
}

} // namespace snell::test
