#pragma once
// One glTF mesh primitive as a triangle list in snell's vertex layout
// (internal to snell_gltf): attributes read through the checked accessors,
// strips and fans expanded, normals made where absent or degenerate (flat,
// as the spec asks, when absent), tangents made where absent (from the
// texture coordinates), the node's transform applied.
#include "engine/objects/mesh.hpp"

#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

namespace tinygltf {
class Model;
struct Primitive;
}

namespace snell::gltf::detail {

// What the model may still hold; each primitive takes its share.
struct Budget {
  uint64_t vertices = 0, indices = 0;
};

// Empty optional: a primitive snell does not draw (points, lines), with the
// reason in *skipped. Over the budget is an error naming the primitive.
std::optional<objects::Mesh> primitive_mesh(const tinygltf::Model& m, const tinygltf::Primitive& p,
                                            const glm::dmat4& world, const std::string& ctx, Budget& budget,
                                            std::string* skipped);

} // namespace snell::gltf::detail
