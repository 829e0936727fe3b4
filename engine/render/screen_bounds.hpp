#pragma once
// The pixels a convex set of world points can cover on screen: the bounds of
// their projections, which hold the projection of their convex hull when
// every point is in front of the eye (w > 0). A planar mirror's view is
// scissored to its outline's bounds, so that its passes shade only there.
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace snell::render {

struct PixelRect {
  uint32_t x = 0, y = 0, width = 0, height = 0;  // width or height 0: nothing on screen
};

// view_proj: snell's camera (Vulkan clip space, y down). The rectangle of a
// width x height viewport, widened by a pixel each way and clamped to it,
// that holds every point's projection; empty when they all lie off one side
// of the screen. Nothing (the whole screen may show) when a point is at or
// behind the eye's plane, where the projection of the hull is unbounded.
std::optional<PixelRect> screen_bounds(const glm::dmat4& view_proj, const std::vector<glm::dvec3>& points,
                                       uint32_t width, uint32_t height);

} // namespace snell::render
