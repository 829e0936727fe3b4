#pragma once
// Reading a glTF accessor with every reference and range checked against the
// model (internal to snell_gltf): component types, normalisation, strides,
// sparse substitution. Errors name the accessor and what is out of range.
#include <cstdint>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace snell::gltf::detail {

// Up to 4 float components per element, as the glTF spec decodes them
// (normalized integers to [0, 1] / [-1, 1], others as their value); `want`
// lists the accessor types accepted (TINYGLTF_TYPE_*). Returns count x
// components floats. ctx prefixes messages ("mesh 2 primitive 0 POSITION").
std::vector<float> read_floats(const tinygltf::Model& m, int accessor, const std::vector<int>& want_types,
                               int& components, const std::string& ctx);

// Unsigned integer indices (SCALAR of UNSIGNED_BYTE, _SHORT or _INT).
std::vector<uint32_t> read_indices(const tinygltf::Model& m, int accessor, const std::string& ctx);

// The element count of an accessor (checked to exist).
size_t accessor_count(const tinygltf::Model& m, int accessor, const std::string& ctx);

} // namespace snell::gltf::detail
