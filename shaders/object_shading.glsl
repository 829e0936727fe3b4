// Shading of opaque objects: GGX metallic-roughness lit by the environment
// (split sum: prefiltered cube x BRDF table; spherical-harmonic irradiance)
// and by the sun as a directional light; metals with Schlick from the seed's
// R0 or the exact conductor Fresnel from their complex index; mirrors; glass
// as its reflection plus the environment straight through (thin-walled,
// until refraction targets exist).
#ifndef SNELL_OBJECT_SHADING_GLSL
#define SNELL_OBJECT_SHADING_GLSL

// Exact Fresnel reflectance of a conductor n + i k from air, unpolarised
// (Born & Wolf; the form of engine/optics/fresnel.cpp's complex Fresnel).
float fresnel_conductor(float cos_i, float n, float k) {
  const float c2 = cos_i * cos_i, s2 = 1.0 - c2;
  const float t0 = n * n - k * k - s2;
  const float a2b2 = sqrt(max(t0 * t0 + 4.0 * n * n * k * k, 0.0));
  const float a = sqrt(max(0.5 * (a2b2 + t0), 0.0));
  const float t1 = a2b2 + c2, t2 = 2.0 * a * cos_i;
  const float rs = (t1 - t2) / (t1 + t2);
  const float t3 = c2 * a2b2 + s2 * s2, t4 = t2 * s2;
  const float rp = rs * (t3 - t4) / (t3 + t4);
  return 0.5 * (rs + rp);
}

vec3 schlick3(float cos_v, vec3 f0) {
  const float m = clamp(1.0 - cos_v, 0.0, 1.0), m2 = m * m;
  return f0 + (1.0 - f0) * (m2 * m2 * m);
}

vec3 sh_irradiance(vec3 n) {
  const vec4 y0 = vec4(0.282095, 0.488603 * n.y, 0.488603 * n.z, 0.488603 * n.x);
  const vec4 y1 = vec4(1.092548 * n.x * n.y, 1.092548 * n.y * n.z, 0.315392 * (3.0 * n.z * n.z - 1.0), 1.092548 * n.x * n.z);
  const float y8 = 0.546274 * (n.x * n.x - n.y * n.y);
  return ibl.sh[0].rgb * y0.x + ibl.sh[1].rgb * y0.y + ibl.sh[2].rgb * y0.z + ibl.sh[3].rgb * y0.w +
         ibl.sh[4].rgb * y1.x + ibl.sh[5].rgb * y1.y + ibl.sh[6].rgb * y1.z + ibl.sh[7].rgb * y1.w + ibl.sh[8].rgb * y8;
}

// GGX's distribution: a^2 / (pi d^2), d = (n.h)^2 (a^2 - 1) + 1, written as
// (n.h)^2 a^2 + (1 - n.h)(1 + n.h): as a small alpha's highlight peaks
// (n.h -> 1) the textbook form's d cancels to a^2, off by 1e-4 relative at
// alpha 0.0025 in float (tests/render/material_probe_gpu_test.cpp).
float ggx_d(float nh, float a) {
  const float a2 = a * a, d = nh * nh * a2 + (1.0 - nh) * (1.0 + nh);
  return a2 / (PI * d * d);
}
float smith_visibility(float nl, float nv, float a) {
  const float a2 = a * a;
  const float gv = nl * sqrt(nv * nv * (1.0 - a2) + a2), gl = nv * sqrt(nl * nl * (1.0 - a2) + a2);
  return 0.5 / max(gv + gl, 1e-7);
}

#endif
