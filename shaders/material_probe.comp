#version 460
// The objects' material functions at given inputs (engine/render/
// material_probe.hpp), as object.frag calls them (object_shading.glsl): per
// case, from (cos_i, n, k, alpha) and (n.h, n.l, n.v, f0), the exact
// conductor Fresnel reflectance at cos_i, Schlick's at cos_i from f0, the
// GGX distribution at n.h and the height-correlated Smith visibility at
// (n.l, n.v), both of GGX alpha.
#extension GL_GOOGLE_include_directive : require
#include "shared/object.h"
#include "common.glsl"
// object_shading.glsl's irradiance reads the IBL constants; the probe never calls it.
layout(std140, binding = 2) uniform Ibl { IblUniforms ibl; };
#include "object_shading.glsl"

layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Cases { vec4 cases[]; };
layout(std430, binding = 1) writeonly buffer Results { vec4 results[]; };
layout(push_constant) uniform Count { uint count; };

void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i >= count) return;
  const vec4 a = cases[2 * i], b = cases[2 * i + 1];
  results[i] = vec4(fresnel_conductor(a.x, a.y, a.z), schlick3(a.x, vec3(b.w)).x, ggx_d(b.x, a.w),
                    smith_visibility(b.y, b.z, a.w));
}
