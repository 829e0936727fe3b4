#include "tests/support/vulkan_fixture.hpp"

#include <cstdlib>
#include <filesystem>
#include <memory>

namespace snell::test {

vk::Context& context() {
  static std::unique_ptr<vk::Context> ctx = [] {
    vk::ContextOptions o;
    o.validate = true;  // always on in tests
    if (const char* d = std::getenv("SNELL_TEST_DEVICE")) o.device = d;
    return std::make_unique<vk::Context>(o);
  }();
  return *ctx;
}

void VulkanTest::SetUp() { start_ = context().validation_message_count(); }

void VulkanTest::TearDown() {
  auto msgs = context().validation_messages();
  if (msgs.size() > start_) {
    std::string all;
    for (size_t i = start_; i < msgs.size(); ++i) all += msgs[i] + "\n";
    ADD_FAILURE() << (msgs.size() - start_) << " validation message(s):\n" << all;
  }
}

std::string assets_dir_or_empty() {
  std::string dir;
  if (const char* e = std::getenv("SNELL_ASSETS_DIR"); e && *e) dir = e;
  else dir = SNELL_TEST_ASSETS_DIR;
  return std::filesystem::is_directory(dir) ? dir : std::string();
}

} // namespace snell::test
