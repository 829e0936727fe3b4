#version 460
// glass_backdrop: the frame as it stands before the glass is drawn, for the
// glass to refract (object.frag, kScreenRefraction): rgb the radiance, a the
// scene depth (reversed Z; 0 where nothing was drawn: the environment). The
// glass turns depth into a point only where its rays look (half this pass's
// cost when done here for every pixel).
// With kChains (the scene has rough glass), also mip 0 of the two chains its
// refraction is blurred from (passes/glass_backdrop_pass.hpp): the radiance
// of what was drawn, premultiplied by w (w = 1 where the depth is not the far
// plane), with w in alpha; and (w d, w), d the drawn point's distance from
// the camera. A point nearer the camera than the rough glass drawn over its
// pixel (glass_front: the glass's distance in alpha, 0 where there is none)
// is in front of the glass, not behind it: it gets w = 0, so that an object
// in front of rough glass never blurs into what the glass shows.
#extension GL_GOOGLE_include_directive : require
#include "shared/view.h"
#include "view_point.glsl"
layout(binding = 0) uniform sampler2D hdr;
layout(binding = 1) uniform sampler2D depth;  // reversed Z: 0 = nothing drawn
layout(std140, binding = 2) uniform View { ViewUniforms view; };
layout(binding = 3) uniform sampler2D glass_front;  // kChains: the rough glass's front faces
layout(constant_id = 0) const bool kChains = false;

layout(location = 0) out vec4 backdrop;
layout(location = 1) out vec4 blur;
layout(location = 2) out vec2 distance;

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  const vec3 rgb = texelFetch(hdr, p, 0).rgb;
  const float z = texelFetch(depth, p, 0).r;
  backdrop = vec4(rgb, z);
  if (!kChains) return;
  blur = vec4(0.0);
  distance = vec2(0.0);
  if (z <= 0.0) return;
  const float d = length(view_point(view, gl_FragCoord.xy, z) - view.camera_pos.xyz);
  const float glass = texelFetch(glass_front, p, 0).a;
  if (glass > 0.0 && d < glass) return;  // in front of the glass
  blur = vec4(rgb, 1.0);
  distance = vec2(d, 1.0);
}
