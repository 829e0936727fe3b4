#pragma once
// The first crossing of a ray with a height field y = H(x, z), in double:
// marched in steps of step_fraction of the distance (at least min_step_m),
// then bisected to tolerance_m. The projected-grid family's reference
// (apps/snell/report/grid_family.cpp: the exact sum of sines per pixel);
// tests/water/test_surface_march.cpp shows it converging under refinement.
#include <glm/vec3.hpp>

#include <functional>
#include <optional>

namespace snell::water {

struct SurfaceMarch {
  double step_fraction = 0.002;  // of the distance marched so far
  double min_step_m = 0.02;
  double tolerance_m = 1e-9;     // the bisection's bracket
  int max_bisections = 60;
};

// The distance along the unit `dir` from `origin` to the first point below
// the surface (its bracket bisected), or none: the origin under the surface,
// or no crossing before t_max.
std::optional<double> march_to_surface(const std::function<double(double x, double z)>& height, const glm::dvec3& origin,
                                       const glm::dvec3& dir, double t_max, const SurfaceMarch& m = {});

} // namespace snell::water
