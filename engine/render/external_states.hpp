#pragma once
// The states imported resources are declared in, shared by every module that
// imports into a render graph (graph::ExternalState: before / after the frame).
#include "engine/graph/resource_desc.hpp"

namespace snell::render {

// Written by the host before the submit (uniforms, wave sets, staging data).
inline constexpr graph::ExternalState kHostWritten{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT,
                                                   VK_IMAGE_LAYOUT_UNDEFINED};
// Read by the host after the fence (readbacks).
inline constexpr graph::ExternalState kHostRead{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT,
                                                VK_IMAGE_LAYOUT_UNDEFINED};
// A persistent texture sampled by fragment shaders (the environment cube).
inline constexpr graph::ExternalState kSampledInFragment{VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                                         VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                                                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
// A persistent storage image read by compute shaders (the ocean's h0).
inline constexpr graph::ExternalState kStorageReadInCompute{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                                            VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
                                                            VK_IMAGE_LAYOUT_GENERAL};

// A persistent storage buffer that compute shaders read and write, frame
// after frame (the ripples' state).
inline constexpr graph::ExternalState kStorageInCompute{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                                        VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
                                                            VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                                        VK_IMAGE_LAYOUT_UNDEFINED};

} // namespace snell::render
