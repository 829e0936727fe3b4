// FrameUniforms: the per-frame constants every scene pass reads (binding 0,
// std140). Written by the host before each submit (engine/render/frame_uniforms.cpp).
#ifndef SNELL_FRAME_H
#define SNELL_FRAME_H
#include "glsl_cpp.h"
#include "projected_grid.h"

#ifdef __cplusplus
namespace snell::gpu {
#endif

// Environment kinds (FrameUniforms.env.z)
#define SNELL_ENV_SKY 0
#define SNELL_ENV_EXR 1

#define SNELL_MAX_CASCADES 4

struct FrameUniforms {
  mat4 view_proj;        // world -> clip, reversed-Z (near = 1, far = 0)
  mat4 inv_view_proj;    // clip -> world
  vec4 camera_pos;       // xyz: camera position (m, relative to render origin); w: unused
  vec4 sun_dir;          // xyz: unit vector toward the sun; w: sun radiance scale (0 for exr envs)
  vec4 sun_color;        // rgb: sun disk radiance; w: cos of the sun's angular radius
  vec4 env;              // x: intensity, y: unused, z: kind (SNELL_ENV_*), w: unused
  vec4 water;            // x: mean water height (m), y: number of surface cascades (0..4), z: 1 = scene has water,
                         // w: 1 = the camera is below the highest possible crest (some water may be seen from below)
  vec4 water_color;      // rgb: radiance scattered up from the water body (stands in for refraction); w: F0
  vec4 cascades[SNELL_MAX_CASCADES]; // per surface cascade: x: image side (m), yz: image centre (x, z), w: 1 = tiles (FFT), 0 = fades at its edge
  vec4 viewport;         // xy: size in pixels, zw: 1/size
  ProjectedGrid grid;    // the water grid (Johanson 2004), relative to grid.origin
};

#ifdef __cplusplus
static_assert(sizeof(FrameUniforms) == 3 * 64 + 14 * 16, "std140 layout of FrameUniforms");
}
#endif
#endif
