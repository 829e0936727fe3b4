#version 460
// Water shading, the seed's composite: Fresnel between the refraction and the
// reflection:
//   (1 - F) * refr + F * (local.rgb * local.a + (1 - local.a) * (env + sun))
// - refr: the objects under the water (the water_refraction pass), each
//   pixel's light attenuated by Beer-Lambert over the water it crossed, down
//   to the object and up to the surface, T = exp(-absorption d), with the
//   water body's light scattered up over the rest: refr = obj T + body (1 - T);
//   the water body alone where no object is below. The objects' pass applies
//   T and stores the result premultiplied with the coverage in alpha, so
//   blended objects under the water go over it as in air.
// - local: the objects' planar reflection (the water_reflection pass), stored
//   premultiplied (rgb = local.rgb * local.a); env + sun elsewhere.
// Both lookups are at this pixel, shifted by the surface slope.
// F from above is the scene's techniques.fresnel (kFresnel); from below it is
// exact, with total internal reflection.
#extension GL_GOOGLE_include_directive : require
#include "shared/frame.h"
#include "shared/view.h"
#include "common.glsl"
layout(std140, binding = 0) uniform Frame { FrameUniforms frame; };
layout(std140, binding = SNELL_VIEW_BINDING) uniform View { ViewUniforms view; };
layout(binding = 1) uniform samplerCube env_cube;
layout(binding = 3) uniform sampler2D normal_tex[SNELL_MAX_CASCADES];
layout(binding = 4) uniform sampler2D env_map;  // environment.parameterization's map (unread for the cube)
#define SNELL_SURFACE_NORMALS
#include "environment.glsl"
#include "water_surface.glsl"
#include "env_param.glsl"

// techniques.fresnel: 0 Schlick, 1 exact, 2 Cg (clamp(bias + scale (1 - cos)^power)).
layout(constant_id = 2) const int kFresnel = 0;
layout(constant_id = 3) const float kCgBias = 0.02;
layout(constant_id = 4) const float kCgScale = 0.98;
layout(constant_id = 5) const float kCgPower = 5.0;
const float kWaterIor = 1.333;  // n_water / n_air
// environment.parameterization for reflections: 0 cube, 1 sphere, 2 dual-paraboloid, 3 latlong.
layout(constant_id = 6) const int kEnvParam = 0;
// The planar reflection of the objects (a scene with objects and water.reflection.enabled).
layout(constant_id = 7) const bool kLocalReflection = false;
layout(constant_id = 8) const float kRipple = 0.03;  // lookup offset (screen fraction) per unit slope
layout(binding = 6) uniform sampler2D local_reflection;
// The refraction of the objects under the water (a scene with objects below it and water.refraction.enabled).
layout(constant_id = 9) const bool kRefraction = false;
layout(constant_id = 10) const float kRefractionRipple = 0.03;
layout(binding = 7) uniform sampler2D refraction_tex;  // premultiplied light at the surface, a: coverage
// Foam where the surface folds (water.foam): the Jacobian of the displacement,
// summed over the cascades as 1 + sum (J_i - 1), below frame.foam.y.
layout(constant_id = 11) const bool kFoam = false;
const float kFoamRamp = 0.1;  // from no foam at the threshold to full foam this far below it
// environment.fog_density (the camera's pass): as object.frag's kFog.
layout(constant_id = 12) const bool kFog = false;

vec3 reflected_environment(vec3 dir) {
  if (kEnvParam == 0) return environment_radiance(env_cube, dir);
  return textureLod(env_map, env_param_uv(kEnvParam, normalize(dir)), 0.0).rgb * frame.env.x;
}

float fresnel_from_above(float cos_v) {
  if (kFresnel == 1) return fresnel_exact(cos_v, 1.0 / kWaterIor);
  if (kFresnel == 2) return clamp(kCgBias + kCgScale * pow(1.0 - cos_v, kCgPower), 0.0, 1.0);
  return fresnel_schlick(cos_v, frame.water_color.w);
}

layout(location = 0) in vec3 world_pos;
layout(location = 1) in vec2 base_xz;
layout(location = 0) out vec4 radiance;

// Both sides of the surface end in the same blend: a direction to look up
// (reflected above, refracted through Snell's window below), the weight of
// the light from that direction, and the water body's light for the rest.
// Choosing the direction and weight per pixel and then doing one lookup and
// one sun lobe keeps CPU drivers, which run both sides of a divergent branch,
// from paying for two of each.
void main() {
  const vec3 slope_fold = surface_slope_fold(base_xz);  // one fetch per cascade for both
  vec3 n = slope_normal(slope_fold.xy);
  const vec3 n_up = n;  // the surface's upward normal, for the foam
  vec3 v = normalize(view.camera_pos.xyz - world_pos);
  vec3 refr = frame.water_color.rgb;
  const float shininess = 1200.0;
  float solid_angle = 2.0 * PI * (1.0 - frame.sun_color.w);
  vec3 dir;
  float w;  // weight of the light arriving along dir
  float local_weight = 0.0;  // 1 where the planar reflection applies (seen from above)
  // view.camera_pos.w is uniform: above every crest the driver skips this side whole.
  if (view.camera_pos.w > 0.5 && view.camera_pos.y < world_pos.y) {
    // Seen from below: light comes down through Snell's window; outside it the
    // surface reflects the water body totally (total internal reflection).
    n = -n;
    float cos_i = max(dot(n, v), 0.0);
    const float eta = kWaterIor;
    float k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    bool window = k > 0.0;
    w = window ? 1.0 - fresnel_exact(cos_i, eta) : 0.0;
    dir = window ? normalize(refract_stable(-v, n, eta)) : n;  // any unit vector where w = 0
  } else {
    if (dot(n, v) < 0.0) n = normalize(n - 1.01 * dot(n, v) * v);  // back-facing normal at grazing view
    dir = reflect(-v, n);
    dir.y = abs(dir.y);  // light reflected downward would hit the water again: take the mirror direction
    w = fresnel_from_above(clamp(dot(n, v), 0.0, 1.0));
    local_weight = 1.0;
  }
  vec3 env = reflected_environment(dir);
  // Sun: a normalised Phong lobe around dir carrying the disk's irradiance.
  // pow(c, n) = exp(n ln c), with ln c = -(x + x^2/2 + ...) for x = 1 - c: one
  // exp instead of pow's log and exp. Where the lobe is above e^-20 of its peak
  // (n x < 20) the dropped terms change it by under 2e-3 relative; beyond, both are ~0.
  float x = 1.0 - clamp(dot(dir, frame.sun_dir.xyz), 0.0, 1.0);
  float lobe = exp(-shininess * x * (1.0 + 0.5 * x)) * (shininess + 2.0) / (2.0 * PI);
  vec3 sun = frame.sun_color.rgb * frame.sun_dir.w * solid_angle * lobe;
  vec3 reflected = env + sun;
  if (kLocalReflection) {
    // The mirrored view put each reflected point where the flat mirror shows
    // it, at this pixel; the slope moves the lookup (the seed's ripple).
    vec2 uv = gl_FragCoord.xy * view.viewport.zw + kRipple * n.xz;
    vec4 local = textureLod(local_reflection, uv, 0.0) * local_weight;
    reflected = local.rgb + (1.0 - local.a) * reflected;
  }
  if (kRefraction) {
    vec2 uv = gl_FragCoord.xy * view.viewport.zw - kRefractionRipple * n.xz;
    // Seen from above only: the objects' light at the surface, absorbed and
    // with the water body's between (premultiplied), over the water body.
    vec4 below = textureLod(refraction_tex, uv, 0.0) * local_weight;
    refr = below.rgb + (1.0 - below.a) * refr;
  }
  vec3 result = (1.0 - w) * refr + w * reflected;
  if (kFoam) {
    const float foam = clamp((frame.foam.y - (1.0 + slope_fold.z)) / kFoamRamp, 0.0, 1.0);
    // A Lambertian white: albedo times the mean sky radiance, plus the sun's irradiance on it.
    const float sun_cos = max(dot(n_up, frame.sun_dir.xyz), 0.0);
    const vec3 foam_light = frame.foam.x * frame.sky_fog.rgb + frame.foam.x / PI * frame.sun_color.rgb * frame.sun_dir.w *
                                                 solid_angle * sun_cos;
    result = mix(result, foam_light, foam);
  }
  if (kFog) result = mix(frame.sky_fog.rgb, result, exp(-frame.sky_fog.w * length(view.camera_pos.xyz - world_pos)));
  radiance = vec4(result, 1.0);
}
