#pragma once
// Mirrored views for planar reflections (the water, mirrors):
// - the reflection about a plane, R = I - 2 n n^T with the plane's offset,
//   whose determinant is -1: a mirrored view turns every triangle's winding
//   around, so its passes flip the front face (ViewInputs::mirrored);
// - Lengyel's oblique near-plane clipping ("Oblique View Frustum Depth
//   Projection and Clipping", JGT 10(2), 2005), redone for snell's reversed-Z
//   Vulkan projection (camera.hpp: near -> z = w, far -> z = 0): the near
//   plane becomes the mirror plane, so nothing behind the mirror leaks into
//   the reflection, and the far plane is tilted to pass through the original
//   frustum's far corner on the plane's side.
#include "engine/render/camera.hpp"

#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace snell::render {

// The plane dot(normal, x) = offset (normal unit). Its front is where
// dot(normal, x) > offset: the side a mirrored view keeps.
struct Plane {
  glm::dvec3 normal{0, 1, 0};
  double offset = 0;
};

// x -> x - 2 (dot(n, x) - offset) n, as a 4x4 affine matrix.
glm::dmat4 reflection_matrix(const Plane& p);

// proj with its near plane replaced by the view-space plane c (c . (x, 1) >= 0
// is kept). Empty when no point of the frustum is on the kept side.
std::optional<glm::dmat4> oblique_projection(const glm::dmat4& proj, const glm::dvec4& c);

// The camera's view of its reflection in `mirror`: view * R, the position and
// forward reflected, the projection clipped obliquely at the mirror. Empty
// when the mirrored frustum holds nothing in front of the mirror (the camera
// behind it, or looking away from its front).
std::optional<CameraMatrices> mirrored_camera(const CameraMatrices& cam, const Plane& mirror);

// The camera unmoved, its near plane on `keep` so that only what lies in
// front of that plane is drawn (the water's refraction: the scene below the
// surface, for a camera above it). Empty when the camera is itself in front
// of the plane or the frustum holds nothing there.
std::optional<CameraMatrices> clipped_camera(const CameraMatrices& cam, const Plane& keep);

} // namespace snell::render
