#pragma once
// Camera matrices: right-handed world, +Y up, vertical field of view in
// degrees, Vulkan clip space (y down, depth 0..1) with reversed Z (near -> 1).
#include "engine/scene/scene.hpp"
#include <glm/mat4x4.hpp>

namespace snell::render {

struct CameraMatrices {
  glm::dmat4 view;
  glm::dmat4 proj;
  glm::dmat4 view_proj;
  glm::dvec3 position;
  glm::dvec3 forward;
};

CameraMatrices camera_matrices(const scene::Camera& cam, double aspect);

// The reversed-Z perspective camera_matrices uses (near -> 1, far -> 0, Vulkan
// clip space with y down): focal = 1 / tan(fov_y / 2).
glm::dmat4 reversed_z_perspective(double focal, double aspect, double near, double far);

} // namespace snell::render
