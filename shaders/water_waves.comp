#version 460
// Sum of sines and Gerstner waves (Finch, GPU Gems ch. 1) evaluated on the
// surface image: displacement (dx, h, dz) and normal + Jacobian.
#extension GL_GOOGLE_include_directive : require
#include "shared/waves.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, binding = 0) readonly buffer Waves { WaveSet set; };
// Texels in row-major order (n x n vec4): buffer stores are several times
// cheaper than image stores on CPU drivers; water_waves_copy copies them into
// the sampled images.
layout(std430, binding = 1) writeonly buffer Displacement { vec4 displacement_texels[]; };
layout(std430, binding = 2) writeonly buffer Normal { vec4 normal_texels[]; };

// Specialization constants (passes/water_waves_pass.cpp): the wave count is
// known per scene, so the loop has a constant trip count and is unrolled; a
// loop over a uniform count costs ~10x on lavapipe.
layout(constant_id = 0) const int kWaves = 1;
layout(constant_id = 1) const bool kGerstner = false;

layout(push_constant) uniform Push {
  vec4 region;  // xy: centre (x, z) in m, z: size (m), w: texels per side
} pc;

void main() {
  ivec2 id = ivec2(gl_GlobalInvocationID.xy);
  int n = int(pc.region.w);
  if (id.x >= n || id.y >= n) return;
  vec2 p = pc.region.xy + ((vec2(id) + 0.5) / float(n) - 0.5) * pc.region.z;

  vec3 disp = vec3(0.0);
  // d/dx and d/dz of the displaced position, for the normal and the Jacobian.
  vec3 dpdx = vec3(1.0, 0.0, 0.0);
  vec3 dpdz = vec3(0.0, 0.0, 1.0);
  const bool gerstner = kGerstner;
  for (int i = 0; i < kWaves; ++i) {
    vec2 d = set.waves[i].dir_k.xy;
    float k = set.waves[i].dir_k.z;
    float a = set.waves[i].dir_k.w;
    float theta = k * dot(d, p) + set.waves[i].phase.x;
    float s = sin(theta), c = cos(theta);
    disp.y += a * s;
    dpdx.y += a * k * d.x * c;
    dpdz.y += a * k * d.y * c;
    if (gerstner) {
      float q = set.waves[i].phase.y;
      disp.x += q * a * d.x * c;
      disp.z += q * a * d.y * c;
      dpdx.x -= q * a * k * d.x * d.x * s;
      dpdx.z -= q * a * k * d.x * d.y * s;
      dpdz.x -= q * a * k * d.y * d.x * s;
      dpdz.z -= q * a * k * d.y * d.y * s;
    }
  }
  vec3 nrm = normalize(cross(dpdz, dpdx));
  float jacobian = dpdx.x * dpdz.z - dpdx.z * dpdz.x;
  displacement_texels[id.y * n + id.x] = vec4(disp, 0.0);
  normal_texels[id.y * n + id.x] = vec4(nrm, jacobian);
}
