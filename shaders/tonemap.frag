#version 460
// Display: exposure, ACES fit and sRGB encoding of the HDR radiance.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(binding = 0) uniform sampler2D hdr;
layout(push_constant) uniform Push { vec4 exposure; } pc;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;
void main() {
  vec3 x = textureLod(hdr, uv, 0.0).rgb * pc.exposure.x;  // one mip level: exact, no derivatives
  color = vec4(srgb_encode(aces_fitted(x)), 1.0);
}
