#pragma once
// The objects technique: asked whether a scene needs it (it has objects), it
// builds what the scene's objects need once (meshes, the objects buffer, the
// image-based lighting: prefiltered cube, BRDF table, irradiance) and
// declares their passes each frame. A scene without objects builds none of it.
#include "engine/render/env_cube.hpp"
#include "engine/render/executor.hpp"
#include "engine/scene/scene.hpp"
#include "engine/vk/memory.hpp"
#include "passes/objects_pass.hpp"

#include <memory>
#include <vector>

namespace snell::render {

class ObjectsModule {
public:
  static bool needed(const scene::Scene& s) { return !s.objects.empty(); }
  // cube: the environment as uploaded into `environment` (for the irradiance).
  ObjectsModule(const vk::Context& ctx, Executor& executor, const scene::Scene& scene, const vk::Image& environment,
                const CubeFaces& cube, VkSampler linear_clamp, VkSampleCountFlagBits samples);
  ~ObjectsModule();

  struct Output {
    graph::ImageHandle hdr, depth;
  };
  // Draws the opaque objects into hdr (the geometry's target) and depth.
  Output add(graph::Graph& g, const passes::SceneInputs& in, const passes::ViewInputs& view, graph::ImageHandle hdr,
             graph::ImageHandle depth) const;

  // The prefiltered cube's mips (mip m: roughness m / (mips - 1)) and its face size.
  static constexpr uint32_t kPrefilterMips = 5;
  static constexpr uint32_t kPrefilterMaxSize = 128;
  static constexpr uint32_t kPrefilterSamples = 256;
  static constexpr uint32_t kBrdfTableSize = 32;
  const vk::Image& prefiltered() const { return prefiltered_; }

private:
  const vk::Context& ctx_;
  vk::Buffer vertices_, indices_, objects_, ibl_;
  vk::Image prefiltered_, brdf_lut_;
  vk::UniqueSampler trilinear_;
  std::vector<passes::ObjectDraw> draws_;
  std::unique_ptr<passes::ObjectsPass> pass_;
};

// Builds the GGX-prefiltered cube of `environment` (a cube sampled in
// fragment shaders) through a one-off graph: kPrefilterMips mips, face size
// min(environment's, kPrefilterMaxSize). Left sampled in fragment shaders.
vk::Image prefilter_environment(const vk::Context& ctx, Executor& executor, const vk::Image& environment,
                                VkSampler sampler, uint32_t samples = ObjectsModule::kPrefilterSamples);

} // namespace snell::render
