#pragma once
// env_prefilter (compute): the prefiltered specular cube for image-based
// lighting, one pass per mip: mip m holds the environment integrated over the
// GGX lobe of roughness m / (mips - 1) (shaders/env_prefilter.comp). Reads the
// environment cube; writes that mip of the target cube. Declared in a scene's
// first frame only: the target is graph history that later frames read as it
// was left (ObjectsModule::import).
#include "engine/graph/graph.hpp"
#include "engine/vk/pipeline.hpp"

namespace snell::passes {

class EnvPrefilterPass {
public:
  static constexpr VkFormat kFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
  explicit EnvPrefilterPass(const vk::Context& ctx);
  // target: a cube of kFormat with `mips` levels (storage + sampled usage);
  // samples: GGX samples per texel for the rough mips.
  graph::ImageHandle add(graph::Graph& g, graph::ImageHandle source, VkSampler sampler, graph::ImageHandle target,
                         uint32_t size, uint32_t mips, uint32_t samples) const;

private:
  const vk::Context& ctx_;
  vk::Pipeline pipeline_;
};

} // namespace snell::passes
