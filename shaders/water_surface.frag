#version 460
// Water shading: Schlick Fresnel between the light from the water body (a
// constant stand-in until refraction targets exist) and the reflected
// environment plus the sun's specular highlight:
//   (1 - F) * refr + F * (env + sun)
#extension GL_GOOGLE_include_directive : require
#include "shared/frame.h"
#include "common.glsl"
layout(std140, binding = 0) uniform Frame { FrameUniforms frame; };
layout(binding = 1) uniform samplerCube env_cube;
layout(binding = 3) uniform sampler2D normal_tex;
#include "environment.glsl"

layout(location = 0) in vec3 world_pos;
layout(location = 1) in vec2 base_xz;
layout(location = 0) out vec4 radiance;

float surface_weight(vec2 p) {
  vec2 d = abs(p - frame.water.zw) / (0.5 * frame.water.y);
  return 1.0 - smoothstep(0.7, 1.0, max(d.x, d.y));
}

void main() {
  vec2 suv = (base_xz - frame.water.zw) / frame.water.y + 0.5;
  vec3 n = normalize(mix(vec3(0.0, 1.0, 0.0), texture(normal_tex, suv).xyz, surface_weight(base_xz)));
  vec3 v = normalize(frame.camera_pos.xyz - world_pos);
  if (dot(n, v) < 0.0) n = normalize(n - 1.01 * dot(n, v) * v);  // back-facing normal at grazing view
  vec3 r = reflect(-v, n);
  r.y = abs(r.y);  // light reflected downward would hit the water again: take the mirror direction
  float f = fresnel_schlick(clamp(dot(n, v), 0.0, 1.0), frame.water_color.w);
  vec3 env = environment_radiance(env_cube, r);
  // Sun: a normalised Phong lobe around the mirror direction carrying the disk's irradiance.
  const float shininess = 1200.0;
  float lobe = pow(max(dot(r, frame.sun_dir.xyz), 0.0), shininess) * (shininess + 2.0) / (2.0 * PI);
  float solid_angle = 2.0 * PI * (1.0 - frame.sun_color.w);
  vec3 sun = frame.sun_color.rgb * frame.sun_dir.w * solid_angle * lobe;
  vec3 refr = frame.water_color.rgb;
  radiance = vec4((1.0 - f) * refr + f * (env + sun), 1.0);
}
