#pragma once
// Includes Debian's vkFFT.h (libvkfft-dev 1.2.26) so it compiles against
// Debian's glslang 12.
//
// Problem: vkFFT.h (in its shader-compile path, twice) writes
//     const glslang_resource_t default_resource = { 32, 6, ..., {1, 1, ...} };
// i.e. it fills glslang's C resource struct BY POSITION with glslang 11's field
// list: 93 ints, then the `limits` struct. glslang 12 added ten more ints
// (max_mesh_output_vertices_ext ... max_dual_source_draw_buffers_ext) before
// `limits`, so the brace-enclosed `limits` initializer lands on an int and GCC
// stops: "cannot convert '<brace-enclosed initializer list>' to 'int'".
//
// Fix (no edit of the system header): after glslang's real C interface is
// declared, the name glslang_resource_t is redirected, for the rest of
// vkFFT.h only, to Glslang11Resource below, whose layout is exactly what the
// initializer lists (93 ints + glslang_limits_t), so it compiles unchanged.
// The only other use of `default_resource` in vkFFT.h is `&default_resource`,
// stored into glslang_input_t::resource (declared before the redirect, so of
// the real type const glslang_resource_t*). Glslang11Resource's operator&
// returns glslang's own default limits, glslang_default_resource() from
// glslang-default-resource-limits (the C form of DefaultTBuiltInResource,
// glslang/Public/ResourceLimits.h), which is complete for glslang 12 and has
// the same values for every field vkFFT lists. vkFFT's values are thus
// replaced by glslang's defaults, which is what glslang 12 expects.
#include <glslang/Include/glslang_c_interface.h>
#include <glslang/Public/resource_limits_c.h>

namespace snell::bench::detail {
struct Glslang11Resource {
  int fields[93];           // glslang 11: MaxLights ... maxDualSourceDrawBuffersEXT
  glslang_limits_t limits;  // nonInductiveForLoops ... generalConstantMatrixVectorIndexing
  const glslang_resource_t* operator&() const { return glslang_default_resource(); }
};
} // namespace snell::bench::detail

#ifndef VKFFT_BACKEND
#define VKFFT_BACKEND 0  // Vulkan
#endif
#define glslang_resource_t ::snell::bench::detail::Glslang11Resource
#include <vkFFT.h>
#undef glslang_resource_t
