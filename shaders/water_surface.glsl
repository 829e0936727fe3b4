// Where a world (x, z) falls in the surface images, and how much of the
// images' displacement applies there: FFT patches tile, the camera-centred
// sines/Gerstner images fade out toward their edge.
#ifndef SNELL_WATER_SURFACE_GLSL
#define SNELL_WATER_SURFACE_GLSL

// Needs `frame` and the sampler arrays displacement_tex / normal_tex declared
// by the including shader (define SNELL_SURFACE_NORMALS to use normals).

// Specialization constants (passes/water_surface_pass.cpp, water_grid_pass.cpp):
// the shader carries no branch for cascades or edge fades the scene lacks.
layout(constant_id = 0) const int kCascades = 1;    // 1..SNELL_MAX_CASCADES surface images
// Bit i set: cascade i tiles (an FFT patch); the others (the sines/Gerstner
// images, the ripples) fade out toward their edge.
layout(constant_id = 1) const int kTileMask = 0;

vec2 cascade_uv(int i, vec2 p) { return (p - frame.cascades[i].yz) / frame.cascades[i].x + 0.5; }

float cascade_weight(int i, vec2 p) {
  if ((kTileMask & (1 << i)) != 0) return 1.0;
  vec2 d = abs(p - frame.cascades[i].yz) / (0.5 * frame.cascades[i].x);
  return 1.0 - smoothstep(0.7, 1.0, max(d.x, d.y));
}

// The loops are unrolled by hand with constant indices: lavapipe's LLVM 15
// (Mesa 22.3) crashes compiling a sampler-array loop indexed by its counter.
#ifdef SNELL_SURFACE_DISPLACEMENT
vec3 cascade_displacement(int i, sampler2D tex, vec2 p) {
  return textureLod(tex, cascade_uv(i, p), 0.0).xyz * cascade_weight(i, p);
}
// Sum of the cascades' displacements (dx, h, dz) at base position p.
vec3 surface_displacement(vec2 p) {
  const int count = kCascades;
  vec3 d = cascade_displacement(0, displacement_tex[0], p);
  if (count > 1) d += cascade_displacement(1, displacement_tex[1], p);
  if (count > 2) d += cascade_displacement(2, displacement_tex[2], p);
  if (count > 3) d += cascade_displacement(3, displacement_tex[3], p);
  if (count > 4) d += cascade_displacement(4, displacement_tex[4], p);
  return d;
}
#endif

#ifdef SNELL_SURFACE_NORMALS
// One fetch of a cascade's normal image: xy its slope (n.xz / n.y), z its
// Jacobian's departure from 1 (the image's w), both faded as its displacement is.
vec3 cascade_slope_fold(int i, sampler2D tex, vec2 p) {
  vec4 n = textureLod(tex, cascade_uv(i, p), 0.0);  // one mip level: exact, no derivatives
  return vec3(n.xz / max(n.y, 1e-3), n.w - 1.0) * cascade_weight(i, p);
}
// Sum over the cascades: xy the slope (slopes add), z the Jacobian's
// departure from 1 (J = 1 + sum (J_i - 1)). A shader that ignores z pays nothing for it.
vec3 surface_slope_fold(vec2 p) {
  const int count = kCascades;
  vec3 s = cascade_slope_fold(0, normal_tex[0], p);
  if (count > 1) s += cascade_slope_fold(1, normal_tex[1], p);
  if (count > 2) s += cascade_slope_fold(2, normal_tex[2], p);
  if (count > 3) s += cascade_slope_fold(3, normal_tex[3], p);
  if (count > 4) s += cascade_slope_fold(4, normal_tex[4], p);
  return s;
}
vec3 slope_normal(vec2 s) { return normalize(vec3(s.x, 1.0, s.y)); }
vec3 surface_normal(vec2 p) { return slope_normal(surface_slope_fold(p).xy); }
#endif

#endif
