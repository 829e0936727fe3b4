#pragma once
// One compute dispatch of a probe shader (optics_probe.comp,
// material_probe.comp): `inputs_per_case` vec4 of inputs per case in a
// storage buffer at binding 0, one vec4 of results per case at binding 1,
// the case count as a push constant, 64 invocations a group. Through a
// one-pass render graph, waited for; returns the results.
#include "engine/vk/context.hpp"

#include <glm/vec4.hpp>

#include <span>
#include <string>
#include <vector>

namespace snell::render {

std::vector<glm::vec4> dispatch_probe(const vk::Context& ctx, const std::string& name, std::span<const uint32_t> spirv,
                                      const std::vector<glm::vec4>& inputs, uint32_t inputs_per_case = 1);

} // namespace snell::render
