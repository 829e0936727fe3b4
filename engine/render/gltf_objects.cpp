#include "engine/render/gltf_objects.hpp"
#include "engine/objects/material_params.hpp"
#include "engine/objects/mesh.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>

namespace snell::render {

uint32_t sampler_key(const gltf::TextureRef& t) {
  return uint32_t(t.wrap_u) + 3 * uint32_t(t.wrap_v) + 9 * (t.nearest ? 1u : 0u);
}

gpu::ObjectGpu gltf_material_gpu(const gltf::Material& m, const glm::mat4& model, bool alpha_to_coverage) {
  using A = gltf::Material::AlphaMode;
  gpu::ObjectGpu g{};
  g.model = model;
  g.normal_model = glm::inverseTranspose(model);
  g.base_color = m.base_color;
  const bool glass = m.transmission > 0.0f;
  g.f0 = glm::vec4(glm::mix(glm::vec3(0.04f), glm::vec3(m.base_color), m.metallic), glass ? 0.0f : m.roughness);
  if (glass) g.f0 = glm::vec4(glm::vec3(std::pow((m.ior - 1) / (m.ior + 1), 2.0f)), 0.0f);
  g.ior_n = glm::vec4(1, 1, 1, m.ior);
  if (glass) g.ior_k.w = m.thickness;  // model space, as KHR_materials_volume gives it
  g.glass = objects::glass_params(m.ior, m.dispersion, m.thickness, glm::dvec3(m.attenuation_color), m.attenuation_distance);
  g.ior_k = glm::vec4(0, 0, 0, m.metallic);
  g.texture = glm::vec4(m.base_color_tex.valid() ? float(SNELL_TEX_IMAGE) : float(SNELL_TEX_NONE), 8.0f,
                        m.transmission, m.alpha_cutoff);
  const int alpha = m.alpha_mode == A::Mask   ? (alpha_to_coverage ? SNELL_ALPHA_COVERAGE : SNELL_ALPHA_MASK)
                    : m.alpha_mode == A::Blend ? SNELL_ALPHA_BLEND
                                               : SNELL_ALPHA_OPAQUE;
  g.kind = glm::ivec4(glass ? SNELL_MAT_GLASS : SNELL_MAT_OPAQUE, 0, alpha, 0);
  g.emissive = glm::vec4(m.emissive * m.emissive_strength, m.normal_scale);
  g.maps = glm::vec4(m.metal_rough_tex.valid() ? 1.0f : 0.0f, m.normal_tex.valid() ? 1.0f : 0.0f,
                     m.occlusion_tex.valid() ? m.occlusion_strength : 0.0f, m.emissive_tex.valid() ? 1.0f : 0.0f);
  // KHR_texture_transform of the base colour texture (the spec's T R S), used for all five.
  const gltf::TextureRef& t = m.base_color_tex.valid() ? m.base_color_tex : m.metal_rough_tex;
  const float c = std::cos(t.rotation), s = std::sin(t.rotation);
  g.uv_xform[0] = glm::vec4(c * t.scale.x, s * t.scale.y, t.offset.x, 0.0f);
  g.uv_xform[1] = glm::vec4(-s * t.scale.x, c * t.scale.y, t.offset.y, 0.0f);
  return g;
}

std::vector<ObjectPart> gltf_parts(const scene::Object& o, const gltf::Model& model,
                                   const std::function<uint32_t(int image, bool srgb)>& slot) {
  const glm::mat4 world(objects::object_to_world(o.position, o.rotation_deg, o.scale));
  const bool scene_material = o.material.type != scene::Material::Type::Opaque;
  const gltf::Material fallback;  // glTF's default material
  std::vector<ObjectPart> parts;
  for (const gltf::Primitive& p : model.primitives) {
    ObjectPart part;
    part.mesh = p.mesh;
    // A geometric property of the model, kept under a scene material too.
    part.double_sided = (p.material >= 0 ? model.materials[size_t(p.material)] : fallback).double_sided;
    if (scene_material) {
      part.gpu = objects::object_gpu(o);
    } else {
      const gltf::Material& m = p.material >= 0 ? model.materials[size_t(p.material)] : fallback;
      part.gpu = gltf_material_gpu(m, world, o.material.alpha_to_coverage);
      const gltf::TextureRef* refs[5] = {&m.base_color_tex, &m.metal_rough_tex, &m.normal_tex, &m.occlusion_tex,
                                         &m.emissive_tex};
      const bool srgb[5] = {true, false, false, false, true};
      for (int k = 0; k < 5; ++k) {
        part.textures[size_t(k)] = refs[k]->valid() ? slot(refs[k]->image, srgb[k]) : 0;
        part.samplers[size_t(k)] = refs[k]->valid() ? sampler_key(*refs[k]) : 0;
      }
    }
    parts.push_back(std::move(part));
  }
  return parts;
}

scene::Camera scene_camera_from_gltf(const scene::Object& o, const gltf::Camera& c, const scene::Camera& base) {
  const glm::dmat4 world = objects::object_to_world(o.position, o.rotation_deg, o.scale) * c.world;
  scene::Camera out = base;
  out.position = glm::dvec3(world * glm::dvec4(0, 0, 0, 1));
  const glm::dvec3 forward = glm::normalize(glm::dmat3(world) * glm::dvec3(0, 0, -1));
  out.target = out.position + forward;
  out.up = glm::normalize(glm::dmat3(world) * glm::dvec3(0, 1, 0));
  if (c.perspective) out.fov_y_deg = glm::degrees(c.yfov_rad);
  out.near = c.znear * o.scale;
  if (c.zfar > 0) out.far = std::max(c.zfar * o.scale, out.near * 2);
  out.gltf_object.clear();
  return out;
}

} // namespace snell::render
