#include "engine/scene/motion.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace snell::scene {

double motion_path_length(const Motion& m) {
  double len = 0;
  for (size_t i = 0; i < m.path.size(); ++i) len += glm::length(m.path[(i + 1) % m.path.size()] - m.path[i]);
  return len;
}

glm::dvec3 motion_offset(const Motion& m, double t) {
  glm::dvec3 out = m.velocity * t;
  const double len = motion_path_length(m);
  if (len <= 0) return out + (m.path.empty() ? glm::dvec3(0) : m.path.front());
  double s = std::fmod(m.speed_mps * t, len);
  if (s < 0) s += len;
  for (size_t i = 0; i < m.path.size(); ++i) {
    const glm::dvec3 a = m.path[i], b = m.path[(i + 1) % m.path.size()];
    const double seg = glm::length(b - a);
    if (s <= seg || i + 1 == m.path.size()) return out + (seg > 0 ? a + (b - a) * std::min(1.0, s / seg) : a);
    s -= seg;
  }
  return out + m.path.front();
}

std::pair<double, double> motion_y_range(const Motion& m) {
  if (m.velocity.y != 0)
    return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double lo = 0, hi = 0;
  for (size_t i = 0; i < m.path.size(); ++i) {
    lo = i == 0 ? m.path[i].y : std::min(lo, m.path[i].y);
    hi = i == 0 ? m.path[i].y : std::max(hi, m.path[i].y);
  }
  return {lo, hi};
}

Scene scene_at(const Scene& s, double t) {
  Scene out = s;
  for (auto& o : out.objects)
    if (o.motion.moves()) {
      o.position += motion_offset(o.motion, t);
      o.motion = Motion{};
    }
  return out;
}

} // namespace snell::scene
