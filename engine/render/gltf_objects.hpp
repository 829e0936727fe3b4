#pragma once
// A scene object of shape gltf as the object passes draw it: one part per
// primitive of the loaded model, each with its mesh (model space), its
// gpu::ObjectGpu from the primitive's glTF material (or from the scene's
// material when the object sets a type other than opaque), and its five
// texture slots.
#include "engine/gltf/gltf_model.hpp"
#include "engine/scene/scene.hpp"
#include "shaders/shared/object.h"

#include <array>
#include <functional>
#include <vector>

namespace snell::render {

struct ObjectPart {
  objects::Mesh mesh;
  gpu::ObjectGpu gpu{};
  std::array<uint32_t, 5> textures{};  // base colour, metal-rough, normal, occlusion, emissive; 0 = white
  std::array<uint32_t, 5> samplers{};  // their samplers (sampler_key()); 0 = linear, repeat
  bool double_sided = true;            // not culled: planes, glTF doubleSided materials
};

// A sampler for a texture reference: 1 + wrap_u + 3 wrap_v + 9 nearest (0: linear repeat, the default).
uint32_t sampler_key(const gltf::TextureRef& t);

// slot(image, srgb): the texture slot of the model's image, uploaded sRGB or linear.
std::vector<ObjectPart> gltf_parts(const scene::Object& o, const gltf::Model& model,
                                   const std::function<uint32_t(int image, bool srgb)>& slot);

// The glTF material's parameters (kind, factors, maps, texture transform) for an object at `model`.
gpu::ObjectGpu gltf_material_gpu(const gltf::Material& m, const glm::mat4& model, bool alpha_to_coverage);

// The scene camera a glTF camera of object o gives (camera.gltf_object):
// its position, view direction (-Z) and up (+Y) through the object's and
// the camera node's transforms, its field of view, near and far (base's
// far when the glTF's is infinite).
scene::Camera scene_camera_from_gltf(const scene::Object& o, const gltf::Camera& c, const scene::Camera& base);

} // namespace snell::render
