#pragma once
// FlyCamera: the demo's look-around / fly controls on top of scene::Camera.
// Yaw is compass-style like the scene's directions (0 = looking along +Z,
// 90 = along +X); pitch is the elevation in degrees, clamped to +-89.
#include "engine/scene/scene.hpp"

namespace snell::demo {

struct FlyInput {
  double forward = 0, right = 0, up = 0;  // -1..1 each (W/S, D/A, Q/E)
  bool fast = false;                      // Shift: 5x speed
  double drag_dx = 0, drag_dy = 0;        // mouse drag this frame, pixels (+x right, +y down)
};

class FlyCamera {
public:
  explicit FlyCamera(const scene::Camera& start);

  // Applies one frame of input over dt seconds. Returns true if the camera moved.
  bool update(const FlyInput& in, double dt);
  // The scene camera: position, target = position + forward, up = +Y, the
  // start camera's fov/near/far.
  scene::Camera camera() const;

  double yaw_deg() const { return yaw_; }
  double pitch_deg() const { return pitch_; }

  double speed_mps = 5.0;
  double degrees_per_pixel = 0.2;

private:
  scene::Camera base_;
  double yaw_ = 0, pitch_ = 0;
};

} // namespace snell::demo
