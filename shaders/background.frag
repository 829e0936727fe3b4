#version 460
// Background: the environment seen through each pixel (camera rays from the
// inverse view-projection), with the sun disk for the analytic sky.
#extension GL_GOOGLE_include_directive : require
#ifdef SNELL_MULTIVIEW
#extension GL_EXT_multiview : require
#endif
#include "shared/frame.h"
#include "view_block.glsl"
layout(std140, binding = 0) uniform Frame { FrameUniforms frame; };
layout(binding = 1) uniform samplerCube env_cube;
#include "environment.glsl"

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 radiance;

void main() {
  vec4 far_p = view.inv_view_proj * vec4(uv * 2.0 - 1.0, 0.0, 1.0);   // reversed-Z: far plane at 0
  vec3 dir = normalize(far_p.xyz / far_p.w - view.camera_pos.xyz);
  if (view.flags.x > 0.5) {
    radiance = vec4(frame.water_color.rgb, 1.0);  // under water: the water body (until volumetric scattering)
    return;
  }
  radiance = vec4(environment_radiance(env_cube, dir) + sun_disk(dir), 1.0);
}
