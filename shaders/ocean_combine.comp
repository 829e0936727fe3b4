#version 460
// ocean_combine: unpacks the inverse-transformed ocean fields (see
// ocean_spectrum.comp for the packing) into the surface images:
//   displacement = (dx, h, dz, 0), normal = (normalize(Tz x Tx), J) with
//   Tx = (1 + ddx_dx, slope_x, ddx_dz), Tz = (ddx_dz, slope_z, 1 + ddz_dz),
//   J = (1 + ddx_dx)(1 + ddz_dz) - ddx_dz^2.
layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, binding = 0) readonly buffer Fields { vec4 fields[]; };  // 2 layers of n x n, row-major
// Texels, row-major; ocean_combine_copy copies them into the sampled images.
layout(std430, binding = 1) writeonly buffer Displacement { vec4 displacement_texels[]; };
layout(std430, binding = 2) writeonly buffer Normal { vec4 normal_texels[]; };

layout(push_constant) uniform Push {
  uint n;
} pc;

void main() {
  ivec2 id = ivec2(gl_GlobalInvocationID.xy);
  if (id.x >= int(pc.n) || id.y >= int(pc.n)) return;
  const uint i = uint(id.y) * pc.n + uint(id.x);
  vec4 a = fields[i];                // h, dx, dz, slope_x
  vec4 b = fields[pc.n * pc.n + i];  // slope_z, ddx_dx, ddz_dz, ddx_dz
  vec3 tx = vec3(1.0 + b.y, a.w, b.w);
  vec3 tz = vec3(b.w, b.x, 1.0 + b.z);
  float jacobian = tx.x * tz.z - b.w * b.w;
  displacement_texels[i] = vec4(a.y, a.x, a.z, 0.0);
  normal_texels[i] = vec4(normalize(cross(tz, tx)), jacobian);
}
