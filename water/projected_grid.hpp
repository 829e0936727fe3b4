#pragma once
// Projected grid (Claes Johanson, "Real-time water rendering: introducing the
// projected grid concept", 2004), CPU half in double precision.
//
// A projector camera, separate from the render camera, casts a regular grid
// (u, v) in [0,1]^2 onto the base plane y = h. The range matrix M_range picks
// the part of the projector's image that covers exactly the water the camera
// can see, including the displacement volume [h - down, h + up] and a
// horizontal displacement of up to `horizontal_m` (choppy / Gerstner):
//   1. camera frustum (8 corners, 12 edges) intersected with the slab: corners
//      inside the slab + edge crossings of the planes y = h - down, y = h + up;
//   2. those points projected onto y = h, each expanded by +-D in x and z
//      (a square containing the disc of radius D);
//   3. projector: at the camera's x, z; mirrored to 2h - y when the camera is
//      under the base plane (the mirrored view sees the same footprint); then
//      pushed to at least h + up + clearance. It has no roll (its x axis is
//      horizontal, so its horizon is a horizontal image line), heading = the
//      camera's, and looks down by the camera's depression clamped to
//      [kMinProjectorDepressionDeg, 90]; the depression is raised further when
//      a footprint point would lie less than kFrontMargin * (projector height)
//      in front of it. Hence it never looks at or above the horizon, every
//      footprint point is in front of it, and the bounding box of their images
//      (M_range) lies below the horizon: every grid (u, v) hits the plane.
//   4. M_projector = inverse(projector_view_proj) * M_range.
// If the frustum misses the slab, `visible` is false: nothing is drawn.
//
// Camera input: any view_proj whose clip cube is x, y in [-1,1], z in [0,1]
// (Vulkan; reversed Z or not, y flipped or not). A far plane at infinity is
// handled by pulling the far corners in to a finite depth.
#include "shaders/shared/projected_grid.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace snell::water {

inline constexpr double kMinProjectorDepressionDeg = 2.0;  // projector looks at least this far below the horizon
inline constexpr double kProjectorClearance_m = 0.01;      // projector height above h + up: this ...
inline constexpr double kProjectorClearanceRel = 0.01;     // ... plus this fraction of (up + down)
inline constexpr double kFrontMargin = 0.05;               // footprint depth >= this * projector height above h
inline constexpr double kMaxLateralSlope = 2.0;            // projector set back until |lateral| / depth <= this for the footprint

struct WaterVolume {
  double height_m = 0;      // base plane y = h (m)
  double up_m = 1;          // maximum upward displacement above h (m, >= 0)
  double down_m = 1;        // maximum downward displacement below h (m, >= 0)
  double horizontal_m = 0;  // maximum horizontal displacement (m, >= 0)
};

struct ProjectedGrid {
  bool visible = false;
  // Johanson's M_projector: (u, v, 0, 1) -> homogeneous world point on the
  // projector's near plane, (u, v, 1, 1) -> on its far plane (w > 0 for both).
  glm::dmat4 grid_to_world_ray{1.0};
  glm::dmat4 projector_view_proj{1.0};  // projector's view_proj (glm RH, depth 0..1), for debugging
  glm::dmat4 range{1.0};                // M_range
  glm::dvec3 projector_pos{0.0};
  double projector_depression_deg = 0;  // angle of the projector's axis below the horizon
  double projector_setback_m = 0;       // how far the projector sits behind the camera (horizontally)
  glm::dvec4 ndc_range{0.0};            // xmin, ymin, xmax, ymax of the footprint in projector NDC
  double max_ray_t = 1;                 // ray parameter (units of near->far segment) beyond the farthest footprint point
  int footprint_points = 0;             // points that defined the range (after the +-D expansion)
};

// Throws snell::Error (BadInput) for a non-finite / singular view_proj or a
// volume with negative or non-finite fields.
ProjectedGrid build_projected_grid(const glm::dmat4& camera_view_proj, const glm::dvec3& camera_pos,
                                   const WaterVolume& vol);

// Where grid vertex (u, v) lands on the plane y = height_m (the vertex shader's
// math, in double): false if its ray does not descend to the plane.
bool grid_point_on_plane(const ProjectedGrid& g, double u, double v, double height_m, glm::dvec3& out);

// Fraction of an n x n grid's vertices (u, v = i / (n - 1)) that land on screen
// (in front of the camera, clip x, y in [-1, 1]) after projection to y = height_m.
// 0 when the grid is not visible. n >= 2.
double on_screen_fraction(const ProjectedGrid& g, const glm::dmat4& camera_view_proj, double height_m, int n);

// Float copy for the vertex shader, with positions relative to `origin`
// (pass the camera position to keep float precision near the viewer).
gpu::ProjectedGrid to_gpu(const ProjectedGrid& g, const WaterVolume& vol, const glm::dvec3& origin,
                          glm::ivec2 grid_vertices);

} // namespace snell::water
