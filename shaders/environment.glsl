// Environment radiance: the scene's cube map plus, for the analytic sky, the sun.
#ifndef SNELL_ENVIRONMENT_GLSL
#define SNELL_ENVIRONMENT_GLSL

vec3 environment_radiance(samplerCube env_cube, vec3 dir) {
  // The cube has one mip level, so the explicit LOD is exact and skips the
  // derivative work (the largest part of a cube lookup on CPU drivers).
  return textureLod(env_cube, dir, 0.0).rgb * frame.env.x;
}

// Radiance of the sun disk seen along dir (0 outside it).
vec3 sun_disk(vec3 dir) {
  float c = dot(normalize(dir), frame.sun_dir.xyz);
  float edge = frame.sun_color.w;
  return frame.sun_color.rgb * frame.sun_dir.w * smoothstep(edge - 2e-5, edge + 2e-5, c);
}

#endif
