#pragma once
// The camera that renders one face of a cube map from `centre`: a 90-degree
// square frustum whose image rows and columns are the face's t and s as the
// Vulkan specification's cube table defines them, so that a texel rendered at
// (s, t) of layer `face` holds the scene along vulkan_cube_direction(face, s, t).
// The table is left-handed: every face camera has a mirrored basis
// (determinant -1), so its triangles arrive clockwise (ViewInputs::mirrored).
#include "engine/render/camera.hpp"

#include <cstdint>

#include <glm/vec3.hpp>

namespace snell::render {

struct CubeFaceCamera {
  CameraMatrices camera;
  bool mirrored = true;  // the view's basis has determinant -1
};

// face: 0 +X, 1 -X, 2 +Y, 3 -Y, 4 +Z, 5 -Z. near, far in m (reversed Z).
CubeFaceCamera cube_face_camera(const glm::dvec3& centre, uint32_t face, double near, double far);

// "px", "nx", "py", "ny", "pz", "nz": the faces in pass names.
const char* cube_face_name(uint32_t face);

} // namespace snell::render
