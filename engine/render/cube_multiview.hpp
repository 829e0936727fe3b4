#pragma once
// A dynamic cube map's six faces in one multiview pass (VkRenderingInfo::
// viewMask 0x3f; the shaders' view constants one per view, indexed by
// gl_ViewIndex: shaders/view_block.glsl), instead of six passes, one a face.
// Six passes are the default. Multiview is used (techniques.cube_faces auto)
// only where the device passes a start-up self-test, and only for cubes whose
// faces hold objects and sky alone: the water's projected grid is computed per
// view, and the blended objects are sorted per face.
//
// The self-test renders a known cube both ways at the cube's size and
// compares them texel by texel: the environment seen from a point (the
// background pass, whose colour follows each view's own inverse
// view-projection) as six single-view passes, and as one six-view pass.
// Lavapipe (Mesa 22.3) fails it: its six-view pass leaves texels of some
// faces unwritten.
#include "engine/render/executor.hpp"
#include "passes/background_pass.hpp"
#include "shaders/shared/frame.h"

#include <array>
#include <cstdint>
#include <string>

namespace snell::render {

struct CubeMultiviewCheck {
  uint32_t size = 0;                    // the cube's side, in texels
  std::array<uint64_t, 6> differing{};  // per face (+X, -X, +Y, -Y, +Z, -Z): texels whose two renders differ
  bool passed() const;
  std::string describe() const;  // "passed at 64^2" or "failed at 64^2: 926 texels differ (-Y 510, -Z 416)"
};

// The device can draw six views at once (multiview, maxMultiviewViewCount >= 6).
bool cube_multiview_supported(const vk::Context& ctx);

// The self-test. background: built with its multiview pipelines; frame: the
// scene's constants (the environment's intensity and the sun).
CubeMultiviewCheck check_cube_multiview(const vk::Context& ctx, Executor& executor,
                                        const passes::BackgroundPass& background, const vk::Image& environment,
                                        VkSampler linear_clamp, const gpu::FrameUniforms& frame, uint32_t size);

} // namespace snell::render
