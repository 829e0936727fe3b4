#version 460
// Fill-rate floor: what a fullscreen pass costs that does 64 dependent scalar
// FMAs per pixel and writes one texel. The coefficients come from push
// constants, so the compiler can neither fold nor shorten the chain. The FMAs
// are written out straight (no loop): lavapipe's LLVM does not unroll a
// 64-trip loop, and its per-iteration mask handling costs ~6x the FMAs.
// Benchmarks report every pass as a ratio to this one (passes/floor_pass.hpp).
layout(push_constant) uniform Push { vec4 k; } pc;  // x: multiplier, y: addend
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;
#define F1 x = fma(x, pc.k.x, pc.k.y);
#define F8 F1 F1 F1 F1 F1 F1 F1 F1
void main() {
  float x = uv.x + uv.y;
  F8 F8 F8 F8 F8 F8 F8 F8
  color = vec4(x, uv, 1.0);
}
