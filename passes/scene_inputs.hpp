#pragma once
// What most scene passes read: the frame constants, the environment cube and
// the shared samplers (SceneInputs, the same for every view), and the view
// they draw for (ViewInputs). Built each frame by engine/render/renderer.cpp.
#include "engine/graph/graph.hpp"
#include "engine/vk/context.hpp"

#include <optional>

namespace snell::passes {

struct SceneInputs {
  graph::BufferHandle uniforms;     // FrameUniforms (shaders/shared/frame.h)
  graph::ImageHandle environment;   // cube map
  VkSampler linear_clamp = VK_NULL_HANDLE;
  VkSampler linear_repeat = VK_NULL_HANDLE;
  graph::ImageHandle env_map;       // environment.parameterization's 2D map (1x1 when it is the cube)
  VkSampler env_map_sampler = VK_NULL_HANDLE;
};

// One view of the scene: its ViewUniforms (shaders/shared/view.h) and the
// size of the targets drawn for it.
struct ViewInputs {
  graph::BufferHandle uniforms;
  uint32_t width = 0, height = 0;
  // A reflection's view (engine/render/mirror.hpp): its transform has
  // determinant -1, so counter-clockwise triangles arrive clockwise.
  bool mirrored = false;
  // The part of the targets the view can show (a planar mirror's outline's
  // bounds on the camera's screen, in pixels): the passes that draw it
  // scissor to it (set_view_scissor). Unset: all of them.
  std::optional<VkRect2D> scissor;
  // Multiview (a dynamic cube's six faces in one pass, engine/render/cube_multiview.hpp):
  // the views drawn at once, the targets one layer each and `uniforms` one
  // ViewUniforms per view; the pipelines must be built with the same mask. 0: one view.
  uint32_t view_mask = 0;
};

// The reads every pass that shades for a view declares: the frame and view
// constants, the environment cube and the parameterization's map.
inline void read_scene(graph::PassBuilder& pass, const SceneInputs& in, const ViewInputs& view) {
  pass.read(in.uniforms, graph::Access::UniformBufferRead);
  pass.read(view.uniforms, graph::Access::UniformBufferRead);
  pass.read(in.environment, graph::Access::SampledFragment);
  pass.read(in.env_map, graph::Access::SampledFragment);
}

} // namespace snell::passes
