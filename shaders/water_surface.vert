#version 460
// Water grid: a square grid around the camera, generated from gl_VertexIndex,
// denser near the centre (quadratic warp), displaced by the surface image.
#extension GL_GOOGLE_include_directive : require
#include "shared/frame.h"
layout(std140, binding = 0) uniform Frame { FrameUniforms frame; };
layout(binding = 2) uniform sampler2D displacement_tex;

layout(location = 0) out vec3 world_pos;
layout(location = 1) out vec2 base_xz;

// Weight of the surface image at p: 1 inside, fading to 0 at its border.
float surface_weight(vec2 p) {
  vec2 d = abs(p - frame.water.zw) / (0.5 * frame.water.y);
  return 1.0 - smoothstep(0.7, 1.0, max(d.x, d.y));
}

void main() {
  int cells = int(frame.grid.y);
  int quad = gl_VertexIndex / 6;
  int corner = gl_VertexIndex % 6;
  const ivec2 offs[6] = ivec2[](ivec2(0, 0), ivec2(1, 0), ivec2(1, 1), ivec2(0, 0), ivec2(1, 1), ivec2(0, 1));
  ivec2 ij = ivec2(quad % cells, quad / cells) + offs[corner];
  vec2 u = vec2(ij) / float(cells) * 2.0 - 1.0;
  vec2 xz = frame.grid.zw + sign(u) * u * u * frame.grid.x;
  base_xz = xz;
  vec2 suv = (xz - frame.water.zw) / frame.water.y + 0.5;
  vec3 disp = textureLod(displacement_tex, suv, 0.0).xyz * surface_weight(xz);
  world_pos = vec3(xz.x, frame.water.x, xz.y) + disp;
  gl_Position = frame.view_proj * vec4(world_pos, 1.0);
}
