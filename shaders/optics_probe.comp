#version 460
// The shaders' optics at given inputs (engine/render/optics_probe.hpp): for
// each case (cos_i, eta = n_from / n_to, f0, sin_i) the exact Fresnel
// reflectance and Schlick's (common.glsl, as water_surface.frag and
// object.frag call them) and refract_stable() (GLSL's refract(), its k
// reformulated within 1/16 of eta = 1) of the ray (sin_i, -cos_i, 0)
// through the normal +Y, as the water's Snell window and the glass use it.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Cases { vec4 cases[]; };
layout(std430, binding = 1) writeonly buffer Results { vec4 results[]; };
layout(push_constant) uniform Count { uint count; };

void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i >= count) return;
  const float cos_i = cases[i].x, eta = cases[i].y, f0 = cases[i].z, sin_i = cases[i].w;
  const vec3 t = refract_stable(vec3(sin_i, -cos_i, 0.0), vec3(0.0, 1.0, 0.0), eta);
  results[i] = vec4(fresnel_exact(cos_i, eta), fresnel_schlick(cos_i, f0), t.x, t.y);
}
