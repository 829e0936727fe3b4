#pragma once
// objects.N.motion (scene.hpp's Motion): where a moving object is at time t.
// Everything in double; the path's arc length is reduced mod its perimeter
// first, so huge times stay on the path.
#include "engine/scene/scene.hpp"

#include <utility>

namespace snell::scene {

// The closed polyline's perimeter (m); 0 when it has no path.
double motion_path_length(const Motion& m);
// The offset from `position` at time t (s): velocity t + the path's point at arc length speed_mps t.
glm::dvec3 motion_offset(const Motion& m, double t);
// The least and greatest y the offset takes over all time (+-infinity when
// the velocity has a vertical part).
std::pair<double, double> motion_y_range(const Motion& m);
// The scene with every moving object's position at time t.
Scene scene_at(const Scene& s, double t);

} // namespace snell::scene
