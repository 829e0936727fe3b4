#include "engine/render/cube_camera.hpp"
#include "engine/core/error.hpp"
#include "engine/render/env_cube.hpp"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace snell::render {

CubeFaceCamera cube_face_camera(const glm::dvec3& centre, uint32_t face, double near, double far) {
  if (face > 5) fail(ErrorKind::Internal, "cube_face_camera: face {} (0..5)", face);
  // The face's axis, and the directions in which s and t grow across it.
  const glm::dvec3 forward = vulkan_cube_direction(face, 0.5, 0.5);
  const glm::dvec3 right = vulkan_cube_direction(face, 1.0, 0.5) - forward;  // s: left to right, as NDC x
  const glm::dvec3 down = vulkan_cube_direction(face, 0.5, 1.0) - forward;   // t: top to bottom, as Vulkan's NDC y
  // View space as camera_matrices has it: x right, y up, looking down -z.
  const glm::dvec3 up = -down;
  glm::dmat4 view(1.0);
  for (int c = 0; c < 3; ++c) {
    view[c][0] = right[c];
    view[c][1] = up[c];
    view[c][2] = -forward[c];
  }
  view[3] = glm::dvec4(-glm::dot(right, centre), -glm::dot(up, centre), glm::dot(forward, centre), 1.0);
  // camera_matrices' projection at 90 degrees and aspect 1 (x = x_v / -z_v, y = -y_v / -z_v).
  const glm::dmat4 p = reversed_z_perspective(1.0, 1.0, near, far);
  CubeFaceCamera out;
  out.camera.view = view;
  out.camera.proj = p;
  out.camera.view_proj = p * view;
  out.camera.position = centre;
  out.camera.forward = forward;
  out.mirrored = glm::determinant(glm::dmat3(view)) < 0.0;
  return out;
}

const char* cube_face_name(uint32_t face) {
  static const char* const names[6] = {"px", "nx", "py", "ny", "pz", "nz"};
  return face < 6 ? names[face] : "?";
}

} // namespace snell::render
