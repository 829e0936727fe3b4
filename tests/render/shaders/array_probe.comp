#version 460
// Test probe: the texel at (0, 0) of each element of a pushed sampler array.
layout(local_size_x = 1) in;
layout(binding = 0) uniform sampler2D tex[4];
layout(std430, binding = 1) writeonly buffer Result { vec4 result[4]; };

void main() {
  // Constant indices, as the water shaders use them.
  result[0] = texelFetch(tex[0], ivec2(0), 0);
  result[1] = texelFetch(tex[1], ivec2(0), 0);
  result[2] = texelFetch(tex[2], ivec2(0), 0);
  result[3] = texelFetch(tex[3], ivec2(0), 0);
}
