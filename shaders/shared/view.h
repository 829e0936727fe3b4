// ViewUniforms: what one view of the scene reads (binding 5, std140): its
// camera, its viewport and the water grid projected for it. The scene-wide
// constants are FrameUniforms (frame.h). One per view: the main camera today;
// cube faces and mirrored cameras each get their own.
// Written by the host before each submit (engine/render/view.cpp).
#ifndef SNELL_VIEW_H
#define SNELL_VIEW_H
#include "glsl_cpp.h"
#include "projected_grid.h"

#ifdef __cplusplus
namespace snell::gpu {
#endif

#define SNELL_VIEW_BINDING 5

struct ViewUniforms {
  mat4 view_proj;      // world -> clip, reversed-Z (near = 1, far = 0)
  mat4 inv_view_proj;  // clip -> world
  vec4 camera_pos;     // xyz: camera position (m); w: 1 = the camera is below the highest possible crest
  vec4 viewport;       // xy: size in pixels, zw: 1/size
  // x: 1 = the camera is under the mean water plane of a scene with water (the
  // background shows the water body). A shader's branches on uniforms read one
  // uniform block only: lavapipe (Mesa 22.3) inlines such values into a new
  // shader variant, and with values from two blocks it compiled one per frame
  // (the soak test saw the resident set grow 360 KiB a frame).
  vec4 flags;
  ProjectedGrid grid;  // the water grid (Johanson 2004) for this camera, relative to grid.origin
};

#ifdef __cplusplus
static_assert(sizeof(ViewUniforms) == 4 * 64 + 32, "std140 layout of ViewUniforms");
}
#endif
#endif
