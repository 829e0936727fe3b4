#version 460
// ocean_combine: unpacks the inverse-transformed ocean fields (see
// ocean_spectrum.comp for the packing) into the surface images:
//   displacement = (dx, h, dz, 0), normal = (normalize(Tz x Tx), J) with
//   Tx = (1 + ddx_dx, slope_x, ddx_dz), Tz = (ddx_dz, slope_z, 1 + ddz_dz),
//   J = (1 + ddx_dx)(1 + ddz_dz) - ddx_dz^2.
layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba32f, binding = 0) readonly uniform image2DArray fields_img;
layout(rgba32f, binding = 1) writeonly uniform image2D displacement_img;
layout(rgba32f, binding = 2) writeonly uniform image2D normal_img;

layout(push_constant) uniform Push {
  uint n;
} pc;

void main() {
  ivec2 id = ivec2(gl_GlobalInvocationID.xy);
  if (id.x >= int(pc.n) || id.y >= int(pc.n)) return;
  vec4 a = imageLoad(fields_img, ivec3(id, 0));  // h, dx, dz, slope_x
  vec4 b = imageLoad(fields_img, ivec3(id, 1));  // slope_z, ddx_dx, ddz_dz, ddx_dz
  vec3 tx = vec3(1.0 + b.y, a.w, b.w);
  vec3 tz = vec3(b.w, b.x, 1.0 + b.z);
  float jacobian = tx.x * tz.z - b.w * b.w;
  imageStore(displacement_img, id, vec4(a.y, a.x, a.z, 0.0));
  imageStore(normal_img, id, vec4(normalize(cross(tz, tx)), jacobian));
}
