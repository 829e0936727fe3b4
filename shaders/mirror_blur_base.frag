#version 460
// mirror<k>/blur_base: mip 0 of a rough planar mirror's two chains
// (passes/mirror_blur_pass.hpp), from its finished view:
// - colour: the view as drawn (premultiplied, alpha the coverage);
// - distance: (w d, w), w = 1 where the view drew something (its depth is
//   not the far plane) and d how far along the mirrored ray that lies beyond
//   the mirror's plane; (0, 0) where only the environment is.
// Their box-filtered mips then give, at any level, the blurred view and the
// mean distance of what was drawn in the texel's footprint.
#extension GL_GOOGLE_include_directive : require
#include "shared/view.h"
#include "view_point.glsl"
layout(binding = 0) uniform sampler2D view_color;
layout(binding = 1) uniform sampler2D view_depth;  // reversed Z, the mirrored view's oblique projection: 0 = nothing
layout(std140, binding = 2) uniform View { ViewUniforms view; };  // the mirrored view
layout(push_constant) uniform Push { vec4 plane; };  // xyz the mirror's unit normal, w its offset (dot(n, x) = w)

layout(location = 0) out vec4 color;
layout(location = 1) out vec2 distance;

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  color = texelFetch(view_color, p, 0);
  const float z = texelFetch(view_depth, p, 0).r;
  distance = vec2(0.0);
  if (z <= 0.0) return;
  const vec3 x = view_point(view, gl_FragCoord.xy, z), u = normalize(x - view.camera_pos.xyz);
  // The ray from the mirrored eye crosses the plane, then runs on to x.
  const float c = abs(dot(plane.xyz, u));
  if (c < 1e-6) return;
  distance = vec2(abs(dot(plane.xyz, x) - plane.w) / c, 1.0);
}
