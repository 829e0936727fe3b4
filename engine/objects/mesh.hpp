#pragma once
// snell::objects: triangle meshes for the scene's objects, in the one vertex
// layout every object pass draws (analytic shapes here, glTF repacked into it).
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace snell::objects {

// Interleaved, 64 bytes: the pipelines' one vertex binding (objects_pass.cpp).
struct Vertex {
  glm::vec3 position;  // object space (m)
  glm::vec3 normal;    // unit
  glm::vec2 uv;
  glm::vec4 tangent;   // xyz unit, w = bitangent sign (glTF convention)
  glm::vec4 color{1.0f};  // linear RGBA (glTF COLOR_0), multiplies the base colour
};
static_assert(sizeof(Vertex) == 64);

struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;  // triangle list, counter-clockwise seen from outside
};

// Centred on the origin. The sphere is a UV sphere (poles on +-Y) with
// `slices` around and `stacks` from pole to pole; the box has full side
// lengths size; the plane lies in y = 0, size.x along X and size.y along Z,
// facing +Y.
Mesh make_sphere(double radius, uint32_t slices = 48, uint32_t stacks = 24);
Mesh make_box(const glm::dvec3& size);
Mesh make_plane(const glm::dvec2& size);

// Object to world: scale, then rotations about the world x, then y, then z
// axes (right-handed, degrees), then the translation: T Rz Ry Rx S.
glm::dmat4 object_to_world(const glm::dvec3& position, const glm::dvec3& rotation_deg, double scale = 1.0);

} // namespace snell::objects
