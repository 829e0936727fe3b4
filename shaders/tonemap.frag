#version 460
// Display: exposure, ACES fit and sRGB encoding of the HDR radiance.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(binding = 0) uniform sampler2D hdr;
layout(push_constant) uniform Push { vec4 exposure; } pc;
// False when the display image's format is _SRGB: the colour attachment
// encodes on store, and the shader's three pow() per pixel are saved.
layout(constant_id = 0) const bool kEncodeSrgb = true;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;
void main() {
  // The display and hdr have the same size: this pixel's texel, unfiltered
  // (bilinear at texel centres is the same value at four times the fetches).
  vec3 x = texelFetch(hdr, ivec2(gl_FragCoord.xy), 0).rgb * pc.exposure.x;
  vec3 y = aces_fitted(x);
  color = vec4(kEncodeSrgb ? srgb_encode(y) : y, 1.0);
}
