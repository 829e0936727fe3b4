// Where a direction lands in the environment.parameterization map, as 2D
// image coordinates; the CPU half of each pair is engine/render/env_param.cpp
// (its header states the conventions). param: 1 sphere, 2 dual-paraboloid
// (the two layers side by side), 3 latlong.
#ifndef SNELL_ENV_PARAM_GLSL
#define SNELL_ENV_PARAM_GLSL

vec2 env_param_uv(int param, vec3 d) {
  if (param == 1) {
    // The seed's sphere map: r = (x, y, z + 1), m = 2 |r|.
    float m = 2.0 * length(vec3(d.xy, d.z + 1.0));
    return m > 1e-20 ? d.xy / m + 0.5 : vec2(1.0, 0.5);
  }
  if (param == 2) {
    // Front layer (z >= 0) in the left half, the mirrored back layer in the right.
    if (d.z >= 0.0) return vec2((d.x / (1.0 + d.z) + 1.0) * 0.25, (d.y / (1.0 + d.z) + 1.0) * 0.5);
    return vec2((-d.x / (1.0 - d.z) + 1.0) * 0.25 + 0.5, (d.y / (1.0 - d.z) + 1.0) * 0.5);
  }
  // Lat-long: longitude from +Z toward +X, 0 at the zenith.
  return vec2(atan(d.x, d.z) / (2.0 * PI) + 0.5, acos(clamp(d.y, -1.0, 1.0)) / PI);
}

#endif
