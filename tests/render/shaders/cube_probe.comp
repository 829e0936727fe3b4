#version 460
// Test probe: the texel a cube map sampler returns along each direction.
layout(local_size_x = 64) in;
layout(binding = 0) uniform samplerCube cube;
layout(std430, binding = 1) readonly buffer Dirs { vec4 dirs[]; };
layout(std430, binding = 2) writeonly buffer Result { vec4 result[]; };
layout(push_constant) uniform Push { uint count; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= count) return;
  result[i] = textureLod(cube, dirs[i].xyz, 0.0);
}
