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

// The squared cosine of the transmitted angle, 1 - eta^2 (1 - cos_i^2)
// (negative: total internal reflection), written (1 - eta)(1 + eta) +
// eta^2 cos_i^2. The same in exact arithmetic, but the textbook form loses
// every digit to 1 - eta^2 sin^2 when eta is near 1 at grazing incidence
// (5e-4 in F at eta = 1 - 1e-6, cos_i = 1e-3; tests/render/
// optics_edges_gpu_test.cpp), where this one's terms are exact or of one
// sign. It cancels only about the critical angle, where the reflectance
// itself is ill-conditioned.
float cos2_transmitted(float cos_i, float eta) {
  return (1.0 - eta) * (1.0 + eta) + eta * eta * (cos_i * cos_i);
}

// GLSL's refract(i, n, eta) for a unit i toward the surface: 0 under total
// internal reflection. Within 1/16 of eta = 1 its k comes from
// cos2_transmitted; farther, the builtin's 1 - eta^2 (1 - c^2) cancels only
// about the critical angle, which is inherent, and the builtin is kept: its
// results do not depend on where it is inlined, which the reformulation's
// did (a dispersive glass's per-channel path must equal its one-index path
// bit for bit at equal indices; they differed by up to 8 ulps).
vec3 refract_stable(vec3 i, vec3 n, float eta) {
  if (abs(eta - 1.0) > 0.0625) return refract(i, n, eta);
  const float c = -dot(n, i);
  const float k = cos2_transmitted(c, eta);
  if (k < 0.0) return vec3(0.0);
  return eta * i + (eta * c - sqrt(k)) * n;
}

// Exact dielectric Fresnel reflectance for unpolarised light, from the medium
// the view ray is in (relative index eta = n_from / n_to); 1 under total
// internal reflection. cos_i = dot(n, v) >= 0.
float fresnel_exact(float cos_i, float eta) {
  const float k = cos2_transmitted(cos_i, eta);
  if (k <= 0.0) return 1.0;
  float cos_t = sqrt(k);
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
