// Body of the FFT compute shaders: rows fft_rows.comp / fft_rows_1f.comp,
// columns (FFT_COLS) fft_cols.comp / fft_cols_1f.comp. The data is a storage
// buffer of layers of N x N elements, row-major, layer after layer, transformed
// in place (rows: data -> tmp, columns: tmp -> data). A stored element
// (STORED) is a vec4 holding two complex numbers (x,y) and (z,w), transformed
// together (FFT_FIELDS 2), or a vec2 holding one (FFT_FIELDS 1). The transform
// always works on vec4 (ELEM): with one field, an invocation transforms two
// adjacent lines at once, line 2l in .xy and 2l + 1 in .zw, so a single field
// costs what two do per complex number (lavapipe, n = 512: 5.4 -> see README)
// and each memory access uses a whole 16-byte pair. One workgroup transforms
// LINES lines (rows, or columns when FFT_COLS; pairs of them with one field)
// of one layer.
// Stockham autosort, all log2(N) stages in shared memory: radix-16 stages, then one radix-2/4/8 stage for the
// remainder. Each of the N/16 invocations owns 16 elements per stage.
// Only the inverse (e^{+i...}) is implemented; the forward transform is
// conj(inverse(conj(x))), applied on load/store (pc.conj = -1).
// Twiddles: tw[m] = e^{+2 pi i m / N}, computed in double on the CPU.
#extension GL_EXT_scalar_block_layout : require
#define ELEM vec4
#if FFT_FIELDS == 1
#define STORED vec2
#else
#define STORED vec4
#endif

// x: N / 16 (N / 32) invocations per line; y: LINES lines per workgroup (so a
// workgroup has >= 64 invocations at small N: fewer, larger workgroups).
layout(local_size_x_id = 0, local_size_y_id = 5) in;
layout(constant_id = 1) const uint N = 64;
layout(constant_id = 2) const uint STAGES16 = 1; // radix-16 stages
layout(constant_id = 3) const uint REM = 4;      // last stage radix (1 = none, 2, 4 or 8)
// N = 512 or 1024 as two stages, radix 32 then N/32 (one shared-memory exchange
// instead of two); 32 elements per invocation, N/32 invocations. STAGES16 and
// REM are then unused.
layout(constant_id = 4) const bool TWO_STAGES32 = false;
layout(constant_id = 5) const uint LINES = 1;
// N = 256 as 16 x 16 with straight-line stages (main16x16).
layout(constant_id = 6) const bool TWO_STAGES16 = false;
// The intermediate (rows output, columns input) is a separate buffer with four
// consecutive rows interleaved: element (x, y) of the dispatch's layer z at
// tmp[((z * N/4 + y/4) * PITCH + x) * 4 + y % 4], so the column pass uses all
// of each cache line it reads (elements y..y+3 of its column) instead of one
// element in four (lavapipe, n = 1024: fft_cols 38-42 -> 29-35 ms). The pitch
// is padded so a column does not map onto a few cache sets. Buffers, not
// images: on CPU drivers a buffer store costs a fraction of an image store.
const uint PITCH = N + 4u;
layout(set = 0, binding = 0, std430) buffer Data { STORED data[]; };  // this dispatch's layers, from its first
layout(set = 0, binding = 1, std430) buffer Tmp { STORED tmp[]; };
layout(set = 0, binding = 2, std430) readonly buffer Twiddles { vec2 tw[]; };
// conj: +1 inverse, -1 forward.
layout(push_constant) uniform Push { float conj; } pc;

shared ELEM sdata[N * LINES];
uint sbase;  // this line's part of sdata
#define SD(i) sdata[sbase + (i)]

// v holds two complex numbers (vec4) or one (vec2); w one.
vec4 cmul(vec4 v, vec2 w) { return vec4(v.x * w.x - v.y * w.y, v.x * w.y + v.y * w.x, v.z * w.x - v.w * w.y, v.z * w.y + v.w * w.x); }
vec2 cmul(vec2 v, vec2 w) { return vec2(v.x * w.x - v.y * w.y, v.x * w.y + v.y * w.x); }
vec4 mul_i(vec4 v) { return vec4(-v.y, v.x, -v.w, v.z); }

const uint T = N / 16;

// All indices into v[] are compile-time constants (no scratch memory on CPU drivers).
// Inverse DFTs (W_R = e^{+2 pi i / R}), in place, natural output order.
void dft2(inout ELEM a, inout ELEM b) {
  ELEM t = a; a = t + b; b = t - b;
}
void dft4(inout ELEM a0, inout ELEM a1, inout ELEM a2, inout ELEM a3) {
  ELEM t0 = a0 + a2, t1 = a0 - a2, t2 = a1 + a3, t3 = mul_i(a1 - a3);
  a0 = t0 + t2; a2 = t0 - t2; a1 = t1 + t3; a3 = t1 - t3;
}
const float H = 0.70710678118654752;  // cos(pi/4)
const float C1 = 0.92387953251128674; // cos(pi/8)
const float S1 = 0.38268343236508977; // sin(pi/8)
void dft8(inout ELEM a0, inout ELEM a1, inout ELEM a2, inout ELEM a3, inout ELEM a4, inout ELEM a5, inout ELEM a6,
          inout ELEM a7) {
  dft4(a0, a2, a4, a6);  // even
  dft4(a1, a3, a5, a7);  // odd
  a3 = cmul(a3, vec2(H, H));
  a5 = mul_i(a5);
  a7 = cmul(a7, vec2(-H, H));
  const ELEM e0 = a0, e1 = a2, e2 = a4, e3 = a6, o0 = a1, o1 = a3, o2 = a5, o3 = a7;
  a0 = e0 + o0; a4 = e0 - o0;
  a1 = e1 + o1; a5 = e1 - o1;
  a2 = e2 + o2; a6 = e2 - o2;
  a3 = e3 + o3; a7 = e3 - o3;
}
// 4 x 4: n = 4 n1 + n2, k = k1 + 4 k2.
void dft16(inout ELEM v[16]) {
  for (uint n2 = 0; n2 < 4; ++n2) dft4(v[n2], v[n2 + 4], v[n2 + 8], v[n2 + 12]);  // -> v[n2 + 4 k1]
  v[5] = cmul(v[5], vec2(C1, S1));   // W^1
  v[6] = cmul(v[6], vec2(H, H));     // W^2
  v[7] = cmul(v[7], vec2(S1, C1));   // W^3
  v[9] = cmul(v[9], vec2(H, H));     // W^2
  v[10] = mul_i(v[10]);              // W^4
  v[11] = cmul(v[11], vec2(-H, H));  // W^6
  v[13] = cmul(v[13], vec2(S1, C1)); // W^3
  v[14] = cmul(v[14], vec2(-H, H));  // W^6
  v[15] = cmul(v[15], vec2(-C1, -S1)); // W^9
  for (uint k1 = 0; k1 < 4; ++k1) dft4(v[4 * k1], v[4 * k1 + 1], v[4 * k1 + 2], v[4 * k1 + 3]);  // X[k1 + 4 k2] in v[4 k1 + k2]
  ELEM t[16] = v;
  for (uint k = 0; k < 16; ++k) v[k] = t[4 * (k % 4) + k / 4];
}

// Twiddles w^r, r = 0..15, for w = tw[step]: four exact table entries, the rest
// as products of at most three of them (error a few float ulp).
void twiddle16(inout ELEM v[16], uint step) {
  const vec2 w1 = tw[step], w2 = tw[2 * step], w4 = tw[4 * step], w8 = tw[8 * step];
  const vec2 w3 = cmul(w1, w2), w5 = cmul(w1, w4), w6 = cmul(w2, w4);
  const vec2 w7 = cmul(w3, w4);
  v[1] = cmul(v[1], w1); v[2] = cmul(v[2], w2); v[3] = cmul(v[3], w3); v[4] = cmul(v[4], w4);
  v[5] = cmul(v[5], w5); v[6] = cmul(v[6], w6); v[7] = cmul(v[7], w7); v[8] = cmul(v[8], w8);
  v[9] = cmul(cmul(v[9], w1), w8); v[10] = cmul(cmul(v[10], w2), w8); v[11] = cmul(cmul(v[11], w3), w8);
  v[12] = cmul(cmul(v[12], w4), w8); v[13] = cmul(cmul(v[13], w5), w8); v[14] = cmul(cmul(v[14], w6), w8);
  v[15] = cmul(cmul(v[15], w7), w8);
}

const vec2 W32[16] = vec2[16](  // e^{+2 pi i k/32}
    vec2(1.0, 0.0), vec2(0.98078528040323043, 0.19509032201612825), vec2(0.92387953251128674, 0.38268343236508978),
    vec2(0.83146961230254524, 0.55557023301960218), vec2(0.70710678118654757, 0.70710678118654746),
    vec2(0.55557023301960229, 0.83146961230254524), vec2(0.38268343236508984, 0.92387953251128674),
    vec2(0.19509032201612833, 0.98078528040323043), vec2(0.0, 1.0), vec2(-0.19509032201612819, 0.98078528040323043),
    vec2(-0.38268343236508973, 0.92387953251128674), vec2(-0.55557023301960196, 0.83146961230254546),
    vec2(-0.70710678118654746, 0.70710678118654757), vec2(-0.83146961230254535, 0.55557023301960218),
    vec2(-0.92387953251128674, 0.38268343236508989), vec2(-0.98078528040323043, 0.19509032201612861));
// Radix 2 x 16: X[k] = E[k] + W^k O[k], X[k + 16] = E[k] - W^k O[k].
void dft32(inout ELEM v[32]) {
  ELEM e[16], o[16];
  for (uint i = 0; i < 16; ++i) {
    e[i] = v[2 * i];
    o[i] = v[2 * i + 1];
  }
  dft16(e);
  dft16(o);
  for (uint k = 0; k < 16; ++k) {
    const ELEM t = cmul(o[k], W32[k]);
    v[k] = e[k] + t;
    v[k + 16] = e[k] - t;
  }
}

int line, layer;  // this invocation's line (row, or column when FFT_COLS; line pair with one field) and layer
// Element e of this workgroup's line: rows read the data, columns the intermediate.
uint tmp_index(uint x, uint y) { return ((uint(layer) * (N / 4u) + y / 4u) * PITCH + x) * 4u + (y & 3u); }
#if FFT_FIELDS == 1
// Lines 2 line and 2 line + 1: adjacent in the intermediate (tmp_index(x, y + 1)
// = tmp_index(x, y) + 1 for even y, tmp_index(x + 1, y) = tmp_index(x, y) + 4:
// one 64-byte cache line holds four elements of both columns) and in the data.
#ifdef FFT_COLS
ELEM load_elem(uint e) { const uint i = tmp_index(2u * uint(line), e); return vec4(tmp[i], tmp[i + 4u]); }
void store_elem(uint e, ELEM v) { const uint i = (uint(layer) * N + e) * N + 2u * uint(line); data[i] = v.xy; data[i + 1u] = v.zw; }
#else
ELEM load_elem(uint e) { const uint i = (uint(layer) * N + 2u * uint(line)) * N + e; return vec4(data[i], data[i + N]); }
void store_elem(uint e, ELEM v) { const uint i = tmp_index(e, 2u * uint(line)); tmp[i] = v.xy; tmp[i + 1u] = v.zw; }
#endif
#else
#ifdef FFT_COLS
ELEM load_elem(uint e) { return tmp[tmp_index(uint(line), e)]; }
void store_elem(uint e, ELEM v) { data[(uint(layer) * N + e) * N + uint(line)] = v; }
#else
ELEM load_elem(uint e) { return data[(uint(layer) * N + uint(line)) * N + e]; }
void store_elem(uint e, ELEM v) { tmp[tmp_index(e, uint(line))] = v; }
#endif
#endif

// TWO_STAGES32: stage 1, radix 32 (Ns = 1): butterfly tid reads tid + r T32 and
// writes 32 tid + r. Stage 2, radix M = N/32 (Ns = 32, the last): butterfly j
// reads j + 32 r, twiddles by tw[j r], writes j + 32 r... in natural order
// (N/M = 32 butterflies: j = tid for M = 32, j = tid + 16 b for M = 16).
void main32(uint tid, ELEM cj) {
  const uint T32 = N / 32, M = N / 32;
  ELEM v[32];
  for (uint r = 0; r < 32; ++r) v[r] = load_elem(tid + r * T32) * cj;
  dft32(v);
  for (uint r = 0; r < 32; ++r) SD(32 * tid + r) = v[r];
  barrier();
  if (M == 32) {
    for (uint r = 0; r < 32; ++r) v[r] = SD(tid + 32 * r);
    const vec2 w16 = tw[16 * tid];
    ELEM a[16], b[16];
    for (uint r = 0; r < 16; ++r) {
      a[r] = v[r];
      b[r] = cmul(v[r + 16], w16);
    }
    twiddle16(a, tid);  // a[r] * w^r, b[r] * w^(16 + r), w = tw[tid]
    twiddle16(b, tid);
    for (uint r = 0; r < 16; ++r) {
      v[r] = a[r];
      v[r + 16] = b[r];
    }
    dft32(v);
    for (uint r = 0; r < 32; ++r) store_elem(tid + 32 * r, v[r] * cj);
  } else {  // M == 16: two butterflies j = tid + 16 b; element (b, r) = tid + 16 (b + 2 r)
    for (uint bb = 0; bb < 2; ++bb) {
      const uint j = tid + 16 * bb;
      ELEM a[16];
      for (uint r = 0; r < 16; ++r) a[r] = SD(j + 32 * r);
      twiddle16(a, j);
      dft16(a);
      for (uint r = 0; r < 16; ++r) store_elem(j + 32 * r, a[r] * cj);
    }
  }
}

// N = 256: stage 1 radix 16 (Ns = 1) reads tid + 16 r, writes 16 tid + r;
// stage 2 radix 16 (Ns = 16, last) reads tid + 16 r, twiddles by tw[tid r],
// writes tid + 16 r.
void main16x16(uint tid, ELEM cj) {
  ELEM v[16];
  for (uint r = 0; r < 16; ++r) v[r] = load_elem(tid + 16 * r) * cj;
  dft16(v);
  for (uint r = 0; r < 16; ++r) SD(16 * tid + r) = v[r];
  barrier();
  for (uint r = 0; r < 16; ++r) v[r] = SD(tid + 16 * r);
  twiddle16(v, tid);
  dft16(v);
  for (uint r = 0; r < 16; ++r) store_elem(tid + 16 * r, v[r] * cj);
}

void main() {
  const uint tid = gl_LocalInvocationID.x;
  line = int(gl_WorkGroupID.x * LINES + gl_LocalInvocationID.y);
  sbase = gl_LocalInvocationID.y * N;
  layer = int(gl_WorkGroupID.z);
  const ELEM cj = vec4(1.0, pc.conj, 1.0, pc.conj);
  if (TWO_STAGES32) {
    main32(tid, cj);
    return;
  }
  if (TWO_STAGES16) {
    main16x16(tid, cj);
    return;
  }
  const bool has_rem = REM > 1;
  ELEM v[16];
  // Stockham stage of radix R with sub-length Ns: butterfly j reads elements
  // j + r N/R, multiplies element r by tw[(j mod Ns) r N/(Ns R)], does a DFT-R
  // and writes element r to (j - j mod Ns) R + j mod Ns + r Ns.
  // Radix-16 stages: butterfly j = tid.
  for (uint r = 0; r < 16; ++r) v[r] = load_elem(tid + r * T) * cj;
  uint Ns = 1;
  if (STAGES16 == 1) {  // n = 16..128: straight-line first stage (Ns = 1, k = 0, d = 16 tid)
    dft16(v);
    if (has_rem) {
      for (uint r = 0; r < 16; ++r) SD(16 * tid + r) = v[r];
      barrier();
    } else {
      for (uint r = 0; r < 16; ++r) store_elem(16 * tid + r, v[r] * cj);
    }
    Ns = 16;
  } else for (uint s = 0; s < STAGES16; ++s) {
    const bool last = !has_rem && s + 1 == STAGES16;
    if (s > 0) {
      for (uint r = 0; r < 16; ++r) v[r] = SD(tid + r * T);
      if (!last) barrier();  // everyone has read before sdata is overwritten
    }
    const uint k = tid & (Ns - 1);
    if (s > 0) twiddle16(v, k * (T / Ns));  // k = 0 in the first stage
    dft16(v);
    const uint d = (tid - k) * 16 + k;
    if (last) {
      for (uint r = 0; r < 16; ++r) store_elem(d + r * Ns, v[r] * cj);
    } else {
      for (uint r = 0; r < 16; ++r) SD(d + r * Ns) = v[r];
      barrier();
    }
    Ns *= 16;
  }
  // Last stage, radix REM (Ns = N / REM, so k = j, twiddle index j r, output j + r Ns):
  // B = 16 / REM butterflies j = tid + b T; element (b, r) = tid + (b + B r) T is v[b + B r].
  if (has_rem) {
    const uint B = 16 / REM;
    for (uint q = 0; q < 16; ++q) v[q] = SD(tid + q * T);
    for (uint b = 0; b < B; ++b) {
      const uint j = tid + b * T;
      // w^r from exact tw[j], tw[2j], tw[4j] and products of at most two (REM = 8).
      const vec2 w1 = tw[j];
      const vec2 w2 = REM >= 4 ? tw[2 * j] : w1;
      const vec2 w4 = REM == 8 ? tw[4 * j] : w1;
      vec2 w[8];
      w[1] = w1; w[2] = w2; w[3] = cmul(w1, w2); w[4] = w4;
      w[5] = cmul(w1, w4); w[6] = cmul(w2, w4); w[7] = cmul(w[3], w4);
      for (uint r = 1; r < REM; ++r) v[b + B * r] = cmul(v[b + B * r], w[r]);
    }
    if (REM == 8) {
      for (uint b = 0; b < 2; ++b) dft8(v[b], v[b + 2], v[b + 4], v[b + 6], v[b + 8], v[b + 10], v[b + 12], v[b + 14]);
    } else if (REM == 4) {
      for (uint b = 0; b < 4; ++b) dft4(v[b], v[b + 4], v[b + 8], v[b + 12]);
    } else {
      for (uint b = 0; b < 8; ++b) dft2(v[b], v[b + 8]);
    }
    for (uint b = 0; b < B; ++b)
      for (uint r = 0; r < REM; ++r) store_elem(tid + b * T + r * Ns, v[b + B * r] * cj);
  }
}
