#version 460
// One mip of the prefiltered specular cube: each texel is the environment
// integrated over the GGX lobe of `roughness` about its direction n, with
// v = n (Karis 2013, the split sum's first factor):
//   P(n) = sum_i L(l_i) (n.l_i) / sum_i (n.l_i),  h_i ~ D(h) (n.h),  l_i = reflect(-n, h_i)
// over a Hammersley set of `samples` points. Roughness 0 copies the source.
#extension GL_GOOGLE_include_directive : require
#include "cube_dir.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform samplerCube source;
layout(binding = 1, rgba16f) uniform writeonly imageCube target;
layout(push_constant) uniform Push {
  float roughness;  // perceptual; alpha = roughness^2
  uint size;        // this mip's face size
  uint samples;
} pc;

const float PI = 3.14159265358979323846;

float radical_inverse(uint i) {
  i = (i << 16u) | (i >> 16u);
  i = ((i & 0x55555555u) << 1u) | ((i & 0xAAAAAAAAu) >> 1u);
  i = ((i & 0x33333333u) << 2u) | ((i & 0xCCCCCCCCu) >> 2u);
  i = ((i & 0x0F0F0F0Fu) << 4u) | ((i & 0xF0F0F0F0u) >> 4u);
  i = ((i & 0x00FF00FFu) << 8u) | ((i & 0xFF00FF00u) >> 8u);
  return float(i) * 2.3283064365386963e-10;
}

void main() {
  const uvec3 id = gl_GlobalInvocationID;
  if (id.x >= pc.size || id.y >= pc.size) return;
  const vec3 n = normalize(cube_face_direction(id.z, (vec2(id.xy) + 0.5) / float(pc.size)));
  vec3 result;
  if (pc.roughness <= 0.0) {
    result = textureLod(source, n, 0.0).rgb;
  } else {
    const float a = pc.roughness * pc.roughness;
    const vec3 up = abs(n.y) < 0.999 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    const vec3 tx = normalize(cross(up, n)), ty = cross(n, tx);
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (uint i = 0u; i < pc.samples; ++i) {
      const float u1 = (float(i) + 0.5) / float(pc.samples), u2 = radical_inverse(i);
      const float cos_h = sqrt((1.0 - u1) / (1.0 + (a * a - 1.0) * u1));
      const float sin_h = sqrt(max(0.0, 1.0 - cos_h * cos_h)), phi = 2.0 * PI * u2;
      const vec3 h = tx * (sin_h * cos(phi)) + ty * (sin_h * sin(phi)) + n * cos_h;
      const vec3 l = 2.0 * dot(n, h) * h - n;
      const float nl = dot(n, l);
      if (nl > 0.0) {
        sum += textureLod(source, l, 0.0).rgb * nl;
        weight += nl;
      }
    }
    result = sum / max(weight, 1e-20);
  }
  imageStore(target, ivec3(id), vec4(result, 1.0));
}
