// Body of the FFT compute shaders (fft_lines.comp: image2D, fft_lines_array.comp:
// image2DArray). One workgroup transforms one line (a row, or a column when
// COLUMNS) of N texels of one layer; each texel holds two complex numbers
// (r,g) and (b,a), transformed together. Stockham autosort, all log2(N) stages
// in shared memory: radix-8 stages, then one radix-2/4 stage for the remainder.
// Each of the N/8 invocations owns 8 elements per stage.
// Only the inverse (e^{+i...}) is implemented; the forward transform is
// conj(inverse(conj(x))), applied on load/store (pc.conj = -1).
// Twiddles: tw[m] = e^{+2 pi i m / N}, computed in double on the CPU.
#extension GL_EXT_scalar_block_layout : require

layout(local_size_x_id = 0) in;               // N / 8
layout(constant_id = 1) const uint N = 64;
layout(constant_id = 2) const uint STAGES8 = 2; // radix-8 stages
layout(constant_id = 3) const uint REM = 1;     // last stage radix (1 = none, 2 or 4)
layout(constant_id = 4) const bool COLUMNS = false;

#ifdef FFT_ARRAY
layout(set = 0, binding = 0, rgba32f) uniform readonly image2DArray src;
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2DArray dst;
#define FFT_COORD(e) ivec3(COLUMNS ? ivec2(line, e) : ivec2(e, line), layer)
#else
layout(set = 0, binding = 0, rgba32f) uniform readonly image2D src;
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D dst;
#define FFT_COORD(e) (COLUMNS ? ivec2(line, e) : ivec2(e, line))
#endif
layout(set = 0, binding = 2, std430) readonly buffer Twiddles { vec2 tw[]; };
layout(push_constant) uniform Push { float conj; } pc;  // +1 inverse, -1 forward

shared vec4 sdata[N];

// v holds two complex numbers; w one.
vec4 cmul(vec4 v, vec2 w) { return vec4(v.x * w.x - v.y * w.y, v.x * w.y + v.y * w.x, v.z * w.x - v.w * w.y, v.z * w.y + v.w * w.x); }
vec4 mul_i(vec4 v) { return vec4(-v.y, v.x, -v.w, v.z); }

const uint T = N / 8;

// All indices into v[] are compile-time constants (no scratch memory on CPU drivers).
void dft2(inout vec4 a, inout vec4 b) {
  vec4 t = a; a = t + b; b = t - b;
}
void dft4(inout vec4 a0, inout vec4 a1, inout vec4 a2, inout vec4 a3) {
  vec4 t0 = a0 + a2, t1 = a0 - a2, t2 = a1 + a3, t3 = mul_i(a1 - a3);
  a0 = t0 + t2; a2 = t0 - t2; a1 = t1 + t3; a3 = t1 - t3;
}
void dft8(inout vec4 v[8]) {
  const float h = 0.70710678118654752;
  // inverse DFT-8 (W8 = e^{+i pi/4}) as two DFT-4 (even, odd) and one radix-2 layer
  vec4 e0 = v[0], e1 = v[2], e2 = v[4], e3 = v[6];
  vec4 o0 = v[1], o1 = v[3], o2 = v[5], o3 = v[7];
  dft4(e0, e1, e2, e3);
  dft4(o0, o1, o2, o3);
  o1 = cmul(o1, vec2(h, h));
  o2 = mul_i(o2);
  o3 = cmul(o3, vec2(-h, h));
  v[0] = e0 + o0; v[4] = e0 - o0;
  v[1] = e1 + o1; v[5] = e1 - o1;
  v[2] = e2 + o2; v[6] = e2 - o2;
  v[3] = e3 + o3; v[7] = e3 - o3;
}

void main() {
  const uint tid = gl_LocalInvocationID.x;
  const int line = int(gl_WorkGroupID.x);
  const int layer = int(gl_WorkGroupID.z);
  const vec4 cj = vec4(1.0, pc.conj, 1.0, pc.conj);
  const bool has_rem = REM > 1;
  vec4 v[8];
  // Stockham stage of radix R with sub-length Ns: butterfly j reads elements
  // j + r N/R, multiplies element r by tw[(j mod Ns) r N/(Ns R)], does a DFT-R
  // and writes element r to (j - j mod Ns) R + j mod Ns + r Ns.
  // Radix-8 stages: butterfly j = tid.
  for (uint r = 0; r < 8; ++r) v[r] = imageLoad(src, FFT_COORD(int(tid + r * T))) * cj;
  uint Ns = 1;
  for (uint s = 0; s < STAGES8; ++s) {
    const bool last = !has_rem && s + 1 == STAGES8;
    if (s > 0) {
      for (uint r = 0; r < 8; ++r) v[r] = sdata[tid + r * T];
      if (!last) barrier();  // everyone has read before sdata is overwritten
    }
    const uint k = tid & (Ns - 1);
    const uint step = k * (T / Ns);
    for (uint r = 1; r < 8; ++r) v[r] = cmul(v[r], tw[step * r]);
    dft8(v);
    const uint d = (tid - k) * 8 + k;
    if (last) {
      for (uint r = 0; r < 8; ++r) imageStore(dst, FFT_COORD(int(d + r * Ns)), v[r] * cj);
    } else {
      for (uint r = 0; r < 8; ++r) sdata[d + r * Ns] = v[r];
      barrier();
    }
    Ns *= 8;
  }
  // Last stage, radix REM (Ns = N / REM, so k = j, twiddle index j r, output j + r Ns):
  // 8 / REM butterflies j = tid + b T reading elements tid + (b + r 8/REM) T.
  if (REM == 4) {
    for (uint q = 0; q < 8; ++q) v[q] = sdata[tid + q * T];  // v[b + 2 r] = element (b, r)
    for (uint b = 0; b < 2; ++b) {
      const uint j = tid + b * T;
      for (uint r = 1; r < 4; ++r) v[b + 2 * r] = cmul(v[b + 2 * r], tw[j * r]);
      dft4(v[b], v[b + 2], v[b + 4], v[b + 6]);
      for (uint r = 0; r < 4; ++r) imageStore(dst, FFT_COORD(int(j + r * Ns)), v[b + 2 * r] * cj);
    }
  } else if (REM == 2) {
    for (uint q = 0; q < 8; ++q) v[q] = sdata[tid + q * T];  // v[b + 4 r] = element (b, r)
    for (uint b = 0; b < 4; ++b) {
      const uint j = tid + b * T;
      v[b + 4] = cmul(v[b + 4], tw[j]);
      dft2(v[b], v[b + 4]);
      imageStore(dst, FFT_COORD(int(j)), v[b] * cj);
      imageStore(dst, FFT_COORD(int(j + Ns)), v[b + 4] * cj);
    }
  }
}
