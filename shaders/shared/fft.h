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
vec4 v[8];

void dft2(uint o) {
  vec4 a = v[o], b = v[o + 1];
  v[o] = a + b; v[o + 1] = a - b;
}
void dft4(uint o) {
  vec4 t0 = v[o] + v[o + 2], t1 = v[o] - v[o + 2];
  vec4 t2 = v[o + 1] + v[o + 3], t3 = mul_i(v[o + 1] - v[o + 3]);
  v[o] = t0 + t2; v[o + 2] = t0 - t2; v[o + 1] = t1 + t3; v[o + 3] = t1 - t3;
}
void dft8() {
  const float h = 0.70710678118654752;
  // even: v0 v2 v4 v6, odd: v1 v3 v5 v7 (inverse: W8 = e^{+i pi/4})
  vec4 e0 = v[0] + v[4], e1 = v[0] - v[4], e2 = v[2] + v[6], e3 = mul_i(v[2] - v[6]);
  vec4 E0 = e0 + e2, E2 = e0 - e2, E1 = e1 + e3, E3 = e1 - e3;
  vec4 o0 = v[1] + v[5], o1 = v[1] - v[5], o2 = v[3] + v[7], o3 = mul_i(v[3] - v[7]);
  vec4 O0 = o0 + o2, O2 = o0 - o2, O1 = o1 + o3, O3 = o1 - o3;
  O1 = cmul(O1, vec2(h, h));
  O2 = mul_i(O2);
  O3 = cmul(O3, vec2(-h, h));
  v[0] = E0 + O0; v[4] = E0 - O0;
  v[1] = E1 + O1; v[5] = E1 - O1;
  v[2] = E2 + O2; v[6] = E2 - O2;
  v[3] = E3 + O3; v[7] = E3 - O3;
}

void main() {
  const uint tid = gl_LocalInvocationID.x;
  const int line = int(gl_WorkGroupID.x);
  const int layer = int(gl_WorkGroupID.z);
  const vec4 cj = vec4(1.0, pc.conj, 1.0, pc.conj);
  const uint stages = STAGES8 + (REM > 1 ? 1 : 0);
  uint Ns = 1;
  for (uint s = 0; s < stages; ++s) {
    const uint R = s < STAGES8 ? 8 : REM;
    const uint B = 8 / R;  // butterflies per invocation
    // Read: element j_b + r N/R = tid + (b + r B) T goes to v[b R + r].
    for (uint b = 0; b < B; ++b)
      for (uint r = 0; r < R; ++r) {
        uint e = tid + (b + r * B) * T;
        if (s == 0) v[b * R + r] = imageLoad(src, FFT_COORD(int(e))) * cj;
        else v[b * R + r] = sdata[e];
      }
    if (s > 0 && s + 1 < stages) barrier();  // all reads done before this stage overwrites sdata
    for (uint b = 0; b < B; ++b) {
      uint j = tid + b * T;
      uint k = j & (Ns - 1);
      uint step = k * (N / (Ns * R));
      for (uint r = 1; r < R; ++r) v[b * R + r] = cmul(v[b * R + r], tw[step * r]);
      if (R == 8) dft8();
      else if (R == 4) dft4(b * 4);
      else dft2(b * 2);
      uint d = (j - k) * R + k;
      for (uint r = 0; r < R; ++r) {
        if (s + 1 == stages) imageStore(dst, FFT_COORD(int(d + r * Ns)), v[b * R + r] * cj);
        else sdata[d + r * Ns] = v[b * R + r];
      }
    }
    if (s + 1 < stages) barrier();
    Ns *= R;
  }
}
