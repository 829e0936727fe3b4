// FrameUniforms: the scene's per-frame constants, the same for every view
// (binding 0, std140); what depends on the camera is in ViewUniforms (view.h).
// Written by the host before each submit (engine/render/frame_uniforms.cpp).
#ifndef SNELL_FRAME_H
#define SNELL_FRAME_H
#include "glsl_cpp.h"

#ifdef __cplusplus
namespace snell::gpu {
#endif

// Environment kinds (FrameUniforms.env.z)
#define SNELL_ENV_SKY 0
#define SNELL_ENV_EXR 1

// Surface cascades: up to four FFT ocean patches (or one wave image) and the ripples (water.ripples).
#define SNELL_MAX_CASCADES 5

struct FrameUniforms {
  vec4 sun_dir;          // xyz: unit vector toward the sun; w: sun radiance scale (0 for exr envs)
  vec4 sun_color;        // rgb: sun disk radiance; w: cos of the sun's angular radius
  vec4 env;              // x: intensity, y: unused, z: kind (SNELL_ENV_*), w: unused
  vec4 water;            // x: mean water height (m), y: number of surface cascades (0..4), z: 1 = scene has water,
                         // w: unused
  vec4 water_color;      // rgb: radiance scattered up from the water body (stands in for refraction); w: F0
  vec4 water_absorption; // rgb: Beer-Lambert absorption per metre of water; w: unused
  vec4 foam;             // x: foam albedo, y: the Jacobian where it starts; zw: unused
  vec4 sky_fog;          // rgb: the mean sky radiance (the light fog scatters toward the eye, and foam's sky light);
                         // w: fog density per metre
  vec4 cascades[SNELL_MAX_CASCADES]; // per surface cascade: x: image side (m), yz: image centre (x, z), w: 1 = tiles (FFT), 0 = fades at its edge
};

#ifdef __cplusplus
static_assert(sizeof(FrameUniforms) == 13 * 16, "std140 layout of FrameUniforms");
}
#endif
#endif
