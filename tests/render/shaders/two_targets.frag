#version 460
// Two colour targets from one draw, each texel naming its pixel and view
// (tests/render/render_pass_gpu_test.cpp).
#extension GL_EXT_multiview : require
layout(location = 0) out vec4 a;
layout(location = 1) out vec4 b;
void main() {
  a = vec4(gl_FragCoord.xy, float(gl_ViewIndex), 1.0);
  b = vec4(2.0 * gl_FragCoord.yx, 0.5, 10.0 + float(gl_ViewIndex));
}
