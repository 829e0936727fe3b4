#pragma once
// glTF materials as snell reads them (internal to snell_gltf): metallic-
// roughness with its textures, and the extensions KHR_materials_transmission,
// _ior, _volume, _dispersion, _emissive_strength and KHR_texture_transform.
#include "engine/gltf/gltf_model.hpp"

#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace snell::gltf::detail {

// Material i of the file; texture references are checked (a texture index
// out of range, or one without an image, is an error naming the material).
Material read_material(const tinygltf::Model& m, int i, std::vector<std::string>& warnings);

} // namespace snell::gltf::detail
