// Where a world (x, z) falls in the surface images, and how much of the
// images' displacement applies there: FFT patches tile, the camera-centred
// sines/Gerstner images fade out toward their edge.
#ifndef SNELL_WATER_SURFACE_GLSL
#define SNELL_WATER_SURFACE_GLSL

vec2 surface_uv(vec2 p) { return (p - frame.water.zw) / frame.water.y + 0.5; }

float surface_weight(vec2 p) {
  if (frame.surface.x > 0.5) return 1.0;
  vec2 d = abs(p - frame.water.zw) / (0.5 * frame.water.y);
  return 1.0 - smoothstep(0.7, 1.0, max(d.x, d.y));
}

#endif
