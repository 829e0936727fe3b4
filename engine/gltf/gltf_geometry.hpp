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

// Empty optional: a primitive snell does not draw (points, lines), with the
// reason in *skipped. vertex_budget: vertices still allowed; reduced.
std::optional<objects::Mesh> primitive_mesh(const tinygltf::Model& m, const tinygltf::Primitive& p,
                                            const glm::dmat4& world, const std::string& ctx, uint64_t& vertex_budget,
                                            std::string* skipped);

} // namespace snell::gltf::detail
