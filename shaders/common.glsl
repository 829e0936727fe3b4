// Shared GLSL helpers: Fresnel, tone mapping, sRGB encoding.
#ifndef SNELL_COMMON_GLSL
#define SNELL_COMMON_GLSL

const float PI = 3.14159265358979323846;

// Schlick's approximation; cos_theta = dot(n, v), clamped by the caller.
float fresnel_schlick(float cos_theta, float f0) {
  float m = clamp(1.0 - cos_theta, 0.0, 1.0);
  float m2 = m * m;
  return f0 + (1.0 - f0) * m2 * m2 * m;
}

// Exact dielectric Fresnel reflectance for unpolarised light, from the medium
// the view ray is in (relative index eta = n_from / n_to); 1 under total
// internal reflection. cos_i = dot(n, v) >= 0.
float fresnel_exact(float cos_i, float eta) {
  float sin2_t = eta * eta * max(1.0 - cos_i * cos_i, 0.0);
  if (sin2_t >= 1.0) return 1.0;
  float cos_t = sqrt(1.0 - sin2_t);
  float rs = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  float rp = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  return 0.5 * (rs * rs + rp * rp);
}

// ACES filmic fit (Narkowicz 2015); same curve as engine/image/tonemap.cpp.
vec3 aces_fitted(vec3 x) {
  const float a = 2.51, b = 0.03, c = 2.43, d = 0.59, e = 0.14;
  return clamp((x * (a * x + b)) / (x * (c * x + d) + e), 0.0, 1.0);
}

vec3 srgb_encode(vec3 linear) {
  vec3 lo = linear * 12.92;
  vec3 hi = 1.055 * pow(linear, vec3(1.0 / 2.4)) - 0.055;
  return mix(lo, hi, step(vec3(0.0031308), linear));
}

#endif
