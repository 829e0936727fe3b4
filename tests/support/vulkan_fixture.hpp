#pragma once
// The Vulkan test fixture: one shared Context per test binary with the Khronos
// validation layer and synchronization validation on. Every test derived from
// VulkanTest fails if any validation message arrived while it ran.
#include "engine/vk/context.hpp"

#include <gtest/gtest.h>
#include <string>

namespace snell::test {

vk::Context& context();

class VulkanTest : public ::testing::Test {
protected:
  void SetUp() override;
  void TearDown() override;
  vk::Context& ctx() { return context(); }

private:
  size_t start_ = 0;
};

// SNELL_ASSETS_DIR (environment) or the CMake default; "" when it does not exist.
std::string assets_dir_or_empty();

} // namespace snell::test
