#include "engine/render/frame_uniforms.hpp"
#include "engine/render/sky_model.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace snell::render {

gpu::FrameUniforms make_frame_uniforms(const scene::Scene& s, const FrameLayout& l) {
  gpu::FrameUniforms u{};

  const auto& env = s.environment;
  const bool sky = env.type == scene::Environment::Type::Sky;
  const glm::dvec3 sun_dir = glm::normalize(env.sun_direction);
  const glm::dvec3 sun = sky ? sun_radiance({sun_dir, env.turbidity}) : glm::dvec3(0);
  u.sun_dir = glm::vec4(glm::vec3(sun_dir), sky ? float(env.sun_intensity) : 0.0f);
  u.sun_color = glm::vec4(glm::vec3(sun), float(std::cos(kSunAngularRadius)));
  u.env = glm::vec4(float(env.intensity), 0.0f, float(sky ? SNELL_ENV_SKY : SNELL_ENV_EXR), 0.0f);

  u.water = glm::vec4(float(s.water.height_m), float(l.cascades.size()), l.has_water ? 1.0f : 0.0f, 0.0f);
  for (size_t i = 0; i < l.cascades.size() && i < SNELL_MAX_CASCADES; ++i) {
    const auto& c = l.cascades[i];
    u.cascades[i] = glm::vec4(float(c.size_m), float(c.centre.x), float(c.centre.y), c.tiles ? 1.0f : 0.0f);
  }
  // Light scattered up out of the water body: a deep-ocean albedo (blue-green)
  // times the mean sky radiance. Stands in for the refraction target.
  const glm::dvec3 albedo(0.004, 0.016, 0.024);
  // F0 of water at normal incidence, ((n - 1) / (n + 1))^2 for n = 1.333: 0.020373.
  const double n_water = 1.333, f0 = std::pow((n_water - 1.0) / (n_water + 1.0), 2.0);
  u.water_color = glm::vec4(glm::vec3(albedo * l.env_mean * env.intensity), float(f0));
  u.water_absorption = glm::vec4(glm::vec3(s.water.absorption), 0.0f);
  u.foam = glm::vec4(float(s.water.foam_albedo), float(s.water.foam_jacobian), 0.0f, 0.0f);
  u.sky_fog = glm::vec4(glm::vec3(l.env_mean * env.intensity), float(env.fog_density));
  return u;
}

} // namespace snell::render
