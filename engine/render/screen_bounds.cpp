#include "engine/render/screen_bounds.hpp"

#include <algorithm>
#include <cmath>

#include <glm/vec4.hpp>

namespace snell::render {

std::optional<PixelRect> screen_bounds(const glm::dmat4& view_proj, const std::vector<glm::dvec3>& points,
                                       uint32_t width, uint32_t height) {
  if (points.empty()) return PixelRect{};
  double x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL;
  for (const glm::dvec3& p : points) {
    const glm::dvec4 c = view_proj * glm::dvec4(p, 1.0);
    if (!(c.w > 1e-9)) return std::nullopt;
    // NDC [-1, 1] to pixels [0, size]: x right, y down.
    const double x = (c.x / c.w * 0.5 + 0.5) * width, y = (c.y / c.w * 0.5 + 0.5) * height;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  // A pixel more each way: a pixel is covered when its centre is inside, and rounding.
  const auto clamp = [](double v, uint32_t size) { return uint32_t(std::clamp(v, 0.0, double(size))); };
  const uint32_t left = clamp(std::floor(x0) - 1, width), right = clamp(std::ceil(x1) + 1, width);
  const uint32_t top = clamp(std::floor(y0) - 1, height), bottom = clamp(std::ceil(y1) + 1, height);
  return PixelRect{left, top, right - left, bottom - top};
}

} // namespace snell::render
