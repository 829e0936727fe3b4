#include "engine/render/camera.hpp"

#include <cmath>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

namespace snell::render {

glm::dmat4 reversed_z_perspective(double f, double aspect, double n, double fa) {
  // z_ndc = near/(-z_view) scaled so near -> 1, far -> 0.
  glm::dmat4 p(0.0);
  p[0][0] = f / aspect;
  p[1][1] = -f;  // Vulkan clip space: y down
  p[2][2] = n / (fa - n);
  p[2][3] = -1.0;
  p[3][2] = n * fa / (fa - n);
  return p;
}

CameraMatrices camera_matrices(const scene::Camera& cam, double aspect) {
  CameraMatrices m;
  m.position = cam.position;
  m.forward = glm::normalize(cam.target - cam.position);
  m.view = glm::lookAtRH(cam.position, cam.target, cam.up);
  m.proj = reversed_z_perspective(1.0 / std::tan(cam.fov_y_deg * M_PI / 360.0), aspect, cam.near, cam.far);
  m.view_proj = m.proj * m.view;
  return m;
}

} // namespace snell::render
