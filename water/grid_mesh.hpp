#pragma once
// The projected grid as a mesh: how many vertices it has for a viewport, and
// its triangle list. The grid's vertices are computed once each on the GPU
// (water_grid pass) and shared through these indices.
#include <glm/vec2.hpp>

#include <cstdint>
#include <vector>

namespace snell::water {

// Vertex counts (across, into the distance) for a width x height viewport with
// about `spacing_px` pixels between neighbouring vertices on screen. The
// projected grid covers more than the screen (its range contains the whole
// displaced volume; 14-50% of it lands on screen in the bundled scenes), so
// the count is sized for half of it on screen, 16..kMaxGridSide per side.
inline constexpr int kMaxGridSide = 2048;
glm::ivec2 grid_dims_for_viewport(uint32_t width, uint32_t height, double spacing_px);

// Two triangles per grid cell, vertex index j * dims.x + i; cell (i, j) gives
// (i,j) (i+1,j) (i+1,j+1) and (i,j) (i+1,j+1) (i,j+1). dims >= 2 each.
std::vector<uint32_t> grid_triangle_indices(glm::ivec2 dims);

} // namespace snell::water
