#include "engine/gltf/gltf_material.hpp"

#include "engine/core/error.hpp"

#include <cmath>

#include <tiny_gltf.h>

namespace snell::gltf::detail {
namespace {

const tinygltf::Value* member(const tinygltf::Value& v, const char* key) {
  if (!v.IsObject() || !v.Has(key)) return nullptr;
  return &v.Get(key);
}
const tinygltf::Value* extension(const tinygltf::ExtensionMap& ext, const char* name) {
  const auto it = ext.find(name);
  return it == ext.end() ? nullptr : &it->second;
}

// A finite number in [lo, hi] at key, else the default; out of range is an error.
float number(const tinygltf::Value* obj, const char* key, float def, double lo, double hi, const std::string& ctx) {
  const tinygltf::Value* v = obj ? member(*obj, key) : nullptr;
  if (!v) return def;
  if (!v->IsNumber()) bad_input("{}: {} is not a number", ctx, key);
  const double x = v->GetNumberAsDouble();
  if (!std::isfinite(x) || x < lo || x > hi) bad_input("{}: {} = {} is outside [{}, {}]", ctx, key, x, lo, hi);
  return float(x);
}

glm::vec3 colour3(const tinygltf::Value* obj, const char* key, glm::vec3 def, const std::string& ctx) {
  const tinygltf::Value* v = obj ? member(*obj, key) : nullptr;
  if (!v) return def;
  if (!v->IsArray() || v->ArrayLen() != 3) bad_input("{}: {} is not an array of 3 numbers", ctx, key);
  glm::vec3 c;
  for (int k = 0; k < 3; ++k) {
    const auto& e = v->Get(k);
    if (!e.IsNumber() || !std::isfinite(e.GetNumberAsDouble()) || e.GetNumberAsDouble() < 0 || e.GetNumberAsDouble() > 1)
      bad_input("{}: {}[{}] is not a number in [0, 1]", ctx, key, k);
    c[k] = float(e.GetNumberAsDouble());
  }
  return c;
}

TextureRef texture_ref(const tinygltf::Model& m, int index, int texcoord, const tinygltf::ExtensionMap& ext,
                       const std::string& ctx, std::vector<std::string>& warnings) {
  TextureRef t;
  if (index < 0) return t;
  if (size_t(index) >= m.textures.size())
    bad_input("{}: texture {} does not exist ({} in the file)", ctx, index, m.textures.size());
  const int source = m.textures[size_t(index)].source;
  if (source < 0 || size_t(source) >= m.images.size()) {
    warnings.push_back(fmt::format("{}: texture {} has no image snell can read; drawn without it", ctx, index));
    return t;
  }
  if (texcoord != 0) warnings.push_back(fmt::format("{}: TEXCOORD_{} is not read; TEXCOORD_0 is used", ctx, texcoord));
  t.image = source;
  t.texcoord = texcoord;
  if (const int si = m.textures[size_t(index)].sampler; si >= 0) {
    if (size_t(si) >= m.samplers.size())
      bad_input("{}: texture {} names sampler {}, which does not exist ({} in the file)", ctx, index, si, m.samplers.size());
    const tinygltf::Sampler& sm = m.samplers[size_t(si)];
    auto wrap = [&](int mode, const char* axis) {
      switch (mode) {
      case TINYGLTF_TEXTURE_WRAP_REPEAT: return TextureRef::Wrap::Repeat;
      case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return TextureRef::Wrap::Clamp;
      case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return TextureRef::Wrap::Mirror;
      default: bad_input("{}: sampler {} wrap{} = {} is not a glTF wrap mode", ctx, si, axis, mode);
      }
    };
    t.wrap_u = wrap(sm.wrapS, "S");
    t.wrap_v = wrap(sm.wrapT, "T");
    t.nearest = sm.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST;
  }
  if (const tinygltf::Value* tt = extension(ext, "KHR_texture_transform")) {
    const std::string c = ctx + " KHR_texture_transform";
    if (const auto* o = member(*tt, "offset"); o && o->IsArray() && o->ArrayLen() == 2)
      t.offset = {float(o->Get(0).GetNumberAsDouble()), float(o->Get(1).GetNumberAsDouble())};
    if (const auto* s = member(*tt, "scale"); s && s->IsArray() && s->ArrayLen() == 2)
      t.scale = {float(s->Get(0).GetNumberAsDouble()), float(s->Get(1).GetNumberAsDouble())};
    t.rotation = number(tt, "rotation", 0.0f, -1e6, 1e6, c);
    if (!std::isfinite(t.offset.x) || !std::isfinite(t.offset.y) || !std::isfinite(t.scale.x) || !std::isfinite(t.scale.y))
      bad_input("{}: offset or scale is not finite", c);
  }
  return t;
}
} // namespace

Material read_material(const tinygltf::Model& m, int i, std::vector<std::string>& warnings) {
  const tinygltf::Material& g = m.materials.at(size_t(i));
  const std::string ctx = fmt::format("material {}{}", i, g.name.empty() ? "" : " ('" + g.name + "')");
  Material out;
  out.name = g.name;
  const auto& pbr = g.pbrMetallicRoughness;
  if (pbr.baseColorFactor.size() != 4) bad_input("{}: baseColorFactor has {} numbers, not 4", ctx, pbr.baseColorFactor.size());
  for (int k = 0; k < 4; ++k) {
    const double c = pbr.baseColorFactor[size_t(k)];
    if (!(c >= 0 && c <= 1)) bad_input("{}: baseColorFactor[{}] = {} is outside [0, 1]", ctx, k, c);
    out.base_color[k] = float(c);
  }
  auto unit = [&](double x, const char* name) {
    if (!(x >= 0 && x <= 1)) bad_input("{}: {} = {} is outside [0, 1]", ctx, name, x);
    return float(x);
  };
  out.metallic = unit(pbr.metallicFactor, "metallicFactor");
  out.roughness = unit(pbr.roughnessFactor, "roughnessFactor");
  out.base_color_tex = texture_ref(m, pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                                   pbr.baseColorTexture.extensions, ctx + " baseColorTexture", warnings);
  out.metal_rough_tex = texture_ref(m, pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                                    pbr.metallicRoughnessTexture.extensions, ctx + " metallicRoughnessTexture", warnings);
  out.normal_tex = texture_ref(m, g.normalTexture.index, g.normalTexture.texCoord, g.normalTexture.extensions,
                               ctx + " normalTexture", warnings);
  out.normal_scale = float(g.normalTexture.scale);
  out.occlusion_tex = texture_ref(m, g.occlusionTexture.index, g.occlusionTexture.texCoord,
                                  g.occlusionTexture.extensions, ctx + " occlusionTexture", warnings);
  out.occlusion_strength = unit(g.occlusionTexture.strength, "occlusionTexture.strength");
  out.emissive_tex = texture_ref(m, g.emissiveTexture.index, g.emissiveTexture.texCoord, g.emissiveTexture.extensions,
                                 ctx + " emissiveTexture", warnings);
  if (g.emissiveFactor.size() == 3)
    out.emissive = {unit(g.emissiveFactor[0], "emissiveFactor[0]"), unit(g.emissiveFactor[1], "emissiveFactor[1]"),
                    unit(g.emissiveFactor[2], "emissiveFactor[2]")};
  if (g.alphaMode == "MASK") out.alpha_mode = Material::AlphaMode::Mask;
  else if (g.alphaMode == "BLEND") out.alpha_mode = Material::AlphaMode::Blend;
  else if (g.alphaMode != "OPAQUE") bad_input("{}: alphaMode \"{}\" is not OPAQUE, MASK or BLEND", ctx, g.alphaMode);
  if (!(g.alphaCutoff >= 0)) bad_input("{}: alphaCutoff = {} is negative", ctx, g.alphaCutoff);
  out.alpha_cutoff = float(std::min(g.alphaCutoff, 1.0));
  out.double_sided = g.doubleSided;

  const auto& ext = g.extensions;
  if (const auto* e = extension(ext, "KHR_materials_emissive_strength"))
    out.emissive_strength = number(e, "emissiveStrength", 1.0f, 0, 1e6, ctx + " KHR_materials_emissive_strength");
  if (const auto* e = extension(ext, "KHR_materials_transmission")) {
    out.transmission = number(e, "transmissionFactor", 0.0f, 0, 1, ctx + " KHR_materials_transmission");
    if (member(*e, "transmissionTexture"))
      warnings.push_back(ctx + ": KHR_materials_transmission's texture is not read (the factor is)");
  }
  if (const auto* e = extension(ext, "KHR_materials_ior")) {
    out.ior = number(e, "ior", 1.5f, 0, 10, ctx + " KHR_materials_ior");
    if (out.ior != 0 && out.ior < 1) bad_input("{} KHR_materials_ior: ior = {} is below 1", ctx, out.ior);
    if (out.ior == 0) out.ior = 1.0f;  // the extension's "0: no refraction" special case
  }
  if (const auto* e = extension(ext, "KHR_materials_volume")) {
    const std::string c = ctx + " KHR_materials_volume";
    out.thickness = number(e, "thicknessFactor", 0.0f, 0, 1e9, c);
    out.attenuation_color = colour3(e, "attenuationColor", glm::vec3(1.0f), c);
    out.attenuation_distance = number(e, "attenuationDistance", 0.0f, 0, 3.4e38, c);
    if (member(*e, "attenuationDistance") && out.attenuation_distance == 0)
      bad_input("{}: attenuationDistance must be > 0", c);
  }
  if (const auto* e = extension(ext, "KHR_materials_dispersion"))
    out.dispersion = number(e, "dispersion", 0.0f, 0, 1e6, ctx + " KHR_materials_dispersion");
  return out;
}

} // namespace snell::gltf::detail
