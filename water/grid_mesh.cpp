#include "water/grid_mesh.hpp"
#include "engine/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace snell::water {

glm::ivec2 grid_dims_for_viewport(uint32_t width, uint32_t height, double spacing_px) {
  if (!(spacing_px > 0) || !std::isfinite(spacing_px) || width == 0 || height == 0)
    bad_input("projected grid: spacing {} px for a {}x{} viewport (spacing must be > 0, size >= 1)", spacing_px,
              width, height);
  // Half of the grid on screen: sqrt(2) more vertices along each side.
  const double per_side = std::sqrt(2.0) / spacing_px;
  auto side = [&](uint32_t px) { return std::clamp(int(std::ceil(px * per_side)) + 1, 16, kMaxGridSide); };
  return {side(width), side(height)};
}

std::vector<uint32_t> grid_triangle_indices(glm::ivec2 dims) {
  if (dims.x < 2 || dims.y < 2) fail(ErrorKind::Internal, "grid_triangle_indices: dims {}x{} < 2", dims.x, dims.y);
  std::vector<uint32_t> out;
  out.reserve(size_t(dims.x - 1) * size_t(dims.y - 1) * 6);
  for (int j = 0; j + 1 < dims.y; ++j)
    for (int i = 0; i + 1 < dims.x; ++i) {
      const uint32_t a = uint32_t(j * dims.x + i), b = a + 1, c = a + uint32_t(dims.x) + 1, d = a + uint32_t(dims.x);
      out.insert(out.end(), {a, b, c, a, c, d});
    }
  return out;
}

} // namespace snell::water
