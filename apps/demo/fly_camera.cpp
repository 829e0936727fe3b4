#include "apps/demo/fly_camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace snell::demo {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

glm::dvec3 direction(double yaw_deg, double pitch_deg) {
  const double y = yaw_deg * kDeg, p = pitch_deg * kDeg;
  return {std::sin(y) * std::cos(p), std::sin(p), std::cos(y) * std::cos(p)};
}

} // namespace

FlyCamera::FlyCamera(const scene::Camera& start) : base_(start) {
  glm::dvec3 f = start.target - start.position;
  const double len = glm::length(f);
  f = len > 0 ? f / len : glm::dvec3(0, 0, 1);
  yaw_ = std::atan2(f.x, f.z) / kDeg;
  pitch_ = std::clamp(std::asin(std::clamp(f.y, -1.0, 1.0)) / kDeg, -89.0, 89.0);
}

bool FlyCamera::update(const FlyInput& in, double dt) {
  bool moved = false;
  if (in.drag_dx != 0 || in.drag_dy != 0) {
    // Look style: dragging right turns right (toward -X when facing +Z in a
    // right-handed, +Y-up world, i.e. decreasing compass yaw); dragging up looks up.
    yaw_ = std::remainder(yaw_ - in.drag_dx * degrees_per_pixel, 360.0);
    pitch_ = std::clamp(pitch_ - in.drag_dy * degrees_per_pixel, -89.0, 89.0);
    moved = true;
  }
  if (in.forward != 0 || in.right != 0 || in.up != 0) {
    const glm::dvec3 f = direction(yaw_, pitch_);
    const glm::dvec3 r = glm::normalize(glm::cross(f, glm::dvec3(0, 1, 0)));
    const double step = speed_mps * (in.fast ? 5.0 : 1.0) * dt;
    base_.position += step * (in.forward * f + in.right * r + in.up * glm::dvec3(0, 1, 0));
    moved = true;
  }
  return moved;
}

scene::Camera FlyCamera::camera() const {
  scene::Camera c = base_;
  c.target = c.position + direction(yaw_, pitch_);
  c.up = {0, 1, 0};
  return c;
}

} // namespace snell::demo
