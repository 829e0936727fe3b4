#include "engine/objects/material_params.hpp"
#include "engine/objects/mesh.hpp"
#include "engine/optics/metals.hpp"

#include <glm/gtc/matrix_inverse.hpp>

namespace snell::objects {
namespace {
optics::Metal published(scene::Material::Metal m) {
  switch (m) {
  case scene::Material::Metal::Silver: return optics::Metal::Silver;
  case scene::Material::Metal::Copper: return optics::Metal::Copper;
  case scene::Material::Metal::Iron: return optics::Metal::Iron;
  case scene::Material::Metal::Aluminum: return optics::Metal::Aluminum;
  default: return optics::Metal::Gold;
  }
}

// Normal reflectance of n + i k.
double r0_of(const glm::dvec2& nk) {
  const double n = nk.x, k = nk.y;
  return ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
}
} // namespace

glm::dvec3 metal_r0(const scene::Material& m) {
  if (m.metal == scene::Material::Metal::Custom) {
    const auto ior = metal_ior(m);
    return {r0_of(ior[0]), r0_of(ior[1]), r0_of(ior[2])};
  }
  return optics::seed_r0(published(m.metal));
}

std::array<glm::dvec2, 3> metal_ior(const scene::Material& m) {
  if (m.metal == scene::Material::Metal::Custom && m.ior_complex.size() == 3)
    return {m.ior_complex[0], m.ior_complex[1], m.ior_complex[2]};
  const auto c = optics::channel_ior(published(m.metal));
  return {glm::dvec2(c[0].real(), c[0].imag()), glm::dvec2(c[1].real(), c[1].imag()),
          glm::dvec2(c[2].real(), c[2].imag())};
}

int alpha_handling(const scene::Material& m) {
  using A = scene::Material::AlphaMode;
  if (m.type != scene::Material::Type::Transparent || m.alpha_mode == A::Opaque) return SNELL_ALPHA_OPAQUE;
  if (m.alpha_mode == A::Mask) return m.alpha_to_coverage ? SNELL_ALPHA_COVERAGE : SNELL_ALPHA_MASK;
  return m.blend == scene::Material::Blend::Additive ? SNELL_ALPHA_ADDITIVE : SNELL_ALPHA_BLEND;
}

glm::vec4 glass_params(double ior, double dispersion, double thickness, const glm::dvec3& attenuation_color,
                       double attenuation_distance) {
  glm::dvec3 sigma(0.0);
  if (attenuation_distance > 0)
    for (int c = 0; c < 3; ++c) sigma[c] = -std::log(std::max(attenuation_color[c], 1e-6)) / attenuation_distance;
  const double spread = (ior - 1.0) * 0.025 * dispersion;
  return glm::vec4(glm::vec3(sigma), float(thickness > 0 ? spread : -1.0));
}

gpu::ObjectGpu object_gpu(const scene::Object& o) {
  using T = scene::Material::Type;
  const scene::Material& m = o.material;
  gpu::ObjectGpu g{};
  const glm::dmat4 model = object_to_world(o.position, o.rotation_deg, o.shape == scene::Object::Shape::Gltf ? o.scale : 1.0);
  g.model = glm::mat4(model);
  g.normal_model = glm::mat4(glm::inverseTranspose(model));
  g.base_color = glm::vec4(glm::vec3(m.base_color), float(m.type == T::Transparent ? m.alpha : 1.0));
  glm::dvec3 f0(0.04);  // a dielectric of n = 1.5
  double roughness = m.roughness;
  if (m.type == T::Metal) f0 = metal_r0(m);
  if (m.type == T::Opaque) f0 = glm::mix(glm::dvec3(0.04), m.base_color, m.metallic);  // glTF metal-rough
  if (m.type == T::Glass) f0 = glm::dvec3(std::pow((m.ior - 1) / (m.ior + 1), 2.0));
  if (m.type == T::Mirror) f0 = glm::dvec3(1.0);
  g.f0 = glm::vec4(glm::vec3(f0), float(roughness));
  const auto ior = metal_ior(m);
  g.ior_n = glm::vec4(float(ior[0].x), float(ior[1].x), float(ior[2].x), float(m.ior));
  g.ior_k = glm::vec4(float(ior[0].y), float(ior[1].y), float(ior[2].y),
                      float(m.type == T::Opaque ? m.metallic : m.type == T::Glass ? m.thickness : 0.0));
  const int tex = m.texture.empty() ? SNELL_TEX_NONE : m.texture == "checker" ? SNELL_TEX_CHECKER : SNELL_TEX_IMAGE;
  g.texture = glm::vec4(float(tex), float(m.texture_scale), float(m.transmission), float(m.alpha_cutoff));
  const int kind = m.type == T::Metal ? SNELL_MAT_METAL
                   : m.type == T::Mirror ? SNELL_MAT_MIRROR
                   : m.type == T::Glass ? SNELL_MAT_GLASS
                   : m.type == T::Transparent ? SNELL_MAT_TRANSPARENT
                                              : SNELL_MAT_OPAQUE;
  g.kind = glm::ivec4(kind, 0, alpha_handling(m), 0);
  g.emissive = glm::vec4(0, 0, 0, 1);
  g.maps = glm::vec4(0);
  g.uv_xform[0] = glm::vec4(1, 0, 0, 0);
  g.uv_xform[1] = glm::vec4(0, 1, 0, 0);
  g.glass = glass_params(m.ior, m.dispersion, m.thickness, m.attenuation_color, m.attenuation_distance);
  return g;
}

} // namespace snell::objects
