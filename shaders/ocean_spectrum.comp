#version 460
// ocean_spectrum: Tessendorf time evolution of the FFT ocean spectrum,
//   h~(k,t) = h0(k) e^{i phi} + conj(h0(-k)) e^{-i phi},  phi = m omega0 t (mod 2 pi),
// with the phase (cos phi, sin phi) of each loop-quantised frequency index m
// taken from a table the CPU fills in double precision every frame. Writes
// the spectra of eight real fields packed two per complex number (A + iB):
//   layer 0: (h + i dx, dz + i slope_x)     layer 1: (slope_z + i ddx_dx, ddz_dz + i ddx_dz)
// dx, dz = lambda IFFT(+i k/|k| h~); derivatives of the SCALED displacement.
layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba32f, binding = 0) readonly uniform image2DArray h0_img;  // layer 0: h0(k), conj h0(-k); layer 1: m, kx, kz
layout(std430, binding = 1) readonly buffer Phases { vec2 phase[]; };  // (cos, sin) per index m
// 2 layers of n x n vec4, row-major (passes/fft_pass.hpp).
layout(std430, binding = 2) writeonly buffer Spectrum { vec4 spectrum[]; };

layout(push_constant) uniform Push {
  float lambda;  // choppiness
  uint n;
} pc;

vec2 cmul(vec2 a, vec2 b) { return vec2(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x); }
vec2 times_i(vec2 a) { return vec2(-a.y, a.x); }

void main() {
  ivec2 id = ivec2(gl_GlobalInvocationID.xy);
  if (id.x >= int(pc.n) || id.y >= int(pc.n)) return;
  vec4 h0 = imageLoad(h0_img, ivec3(id, 0));
  vec4 meta = imageLoad(h0_img, ivec3(id, 1));
  vec2 e = phase[uint(meta.x)];
  vec2 h = cmul(h0.xy, e) + cmul(h0.zw, vec2(e.x, -e.y));
  float kx = meta.y, kz = meta.z;
  float k = sqrt(kx * kx + kz * kz);
  float kinv = k > 0.0 ? 1.0 / k : 0.0;
  float l = pc.lambda;
  vec2 dx = times_i(h) * (l * kx * kinv);
  vec2 dz = times_i(h) * (l * kz * kinv);
  vec2 sx = times_i(h) * kx;
  vec2 sz = times_i(h) * kz;
  vec2 dxx = h * (-l * kx * kx * kinv);
  vec2 dzz = h * (-l * kz * kz * kinv);
  vec2 dxz = h * (-l * kx * kz * kinv);
  const uint i = uint(id.y) * pc.n + uint(id.x);
  spectrum[i] = vec4(h + times_i(dx), dz + times_i(sx));
  spectrum[pc.n * pc.n + i] = vec4(sz + times_i(dxx), dzz + times_i(dxz));
}
