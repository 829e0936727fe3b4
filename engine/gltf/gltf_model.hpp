#pragma once
// snell::gltf: a glTF 2.0 file (.gltf or .glb) as snell draws it: triangle
// meshes in snell's vertex layout with the node hierarchy applied (model
// space), metallic-roughness materials with their extensions, decoded images
// and the cameras. glTF is untrusted input: every index, accessor, buffer
// view, stride and count is checked before use, and sizes are capped
// (Limits). Parsing is tinygltf's (Debian libtinygltf-dev); images are
// decoded by engine/image/ldr_read.
#include "engine/image/ldr_read.hpp"
#include "engine/objects/mesh.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

namespace snell::gltf {

struct Limits {
  uint64_t max_file_bytes = uint64_t(256) << 20;   // the model file, and each buffer or image file it names
  uint64_t max_total_bytes = uint64_t(1) << 30;    // everything read and decoded
  uint64_t max_vertices = uint64_t(1) << 24;       // over all primitives, after expansion to triangle lists
  uint64_t max_indices = uint64_t(3) << 25;        // triangle corners over all primitives (about 100 million)
  uint64_t max_node_visits = uint64_t(1) << 16;    // node instances in the hierarchy (shared subtrees count each time)
  uint32_t max_depth = 64;                         // node nesting
};

struct TextureRef {
  int image = -1;  // into Model::images; -1 none
  int texcoord = 0;
  // KHR_texture_transform: uv' = offset + R(rotation) S(scale) uv.
  glm::vec2 offset{0.0f}, scale{1.0f};
  float rotation = 0.0f;
  // The texture's sampler: wrap in u and v, and magnification.
  enum class Wrap { Repeat, Clamp, Mirror } wrap_u = Wrap::Repeat, wrap_v = Wrap::Repeat;
  bool nearest = false;  // magFilter NEAREST
  bool valid() const { return image >= 0; }
};

struct Material {
  std::string name;
  glm::vec4 base_color{1.0f};  // linear RGBA factor
  float metallic = 1.0f, roughness = 1.0f;
  TextureRef base_color_tex, metal_rough_tex, normal_tex, occlusion_tex, emissive_tex;
  float normal_scale = 1.0f, occlusion_strength = 1.0f;
  glm::vec3 emissive{0.0f};
  float emissive_strength = 1.0f;  // KHR_materials_emissive_strength
  enum class AlphaMode { Opaque, Mask, Blend } alpha_mode = AlphaMode::Opaque;
  float alpha_cutoff = 0.5f;
  bool double_sided = false;
  float transmission = 0.0f;         // KHR_materials_transmission
  float ior = 1.5f;                  // KHR_materials_ior
  float thickness = 0.0f;            // KHR_materials_volume (model space)
  glm::vec3 attenuation_color{1.0f};
  float attenuation_distance = 0.0f;  // 0: none (glTF's +infinity)
  float dispersion = 0.0f;           // KHR_materials_dispersion: 20 / Abbe number
};

struct Primitive {
  objects::Mesh mesh;  // model space: its node's world transform applied
  int material = -1;   // into Model::materials; -1 the glTF default material
};

struct Camera {
  glm::dmat4 world{1.0};  // camera to model space (the camera looks down its -Z)
  bool perspective = true;
  double yfov_rad = 0.8, znear = 0.1, zfar = 0.0;  // zfar 0: infinite
};

struct Model {
  std::vector<Primitive> primitives;
  std::vector<Material> materials;
  std::vector<image::Rgba8Image> images;  // RGBA8 as stored (colour ones are sRGB-encoded)
  std::vector<Camera> cameras;
  std::vector<std::string> warnings;  // unsupported extensions and what was skipped
};

// Throws snell::Error BadInput "<file>: <what is wrong>" for a broken or
// over-limit file, Unsupported for a required extension snell lacks.
Model load_gltf(const std::filesystem::path& file, const Limits& limits = {});
// The same from memory (the fuzzer): `glb` picks the container; external
// files resolve against base_dir (empty: none may be named).
Model load_gltf_memory(const uint8_t* data, size_t size, bool glb, const std::string& origin,
                       const std::filesystem::path& base_dir, const Limits& limits = {});

} // namespace snell::gltf
