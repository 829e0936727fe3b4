#pragma once
// SNELL_REQUIRE_ASSETS=1 (set by .ci/run, where ../shared is always present)
// turns a missing shared-assets folder from a skip into a failure, so CI can
// never pass without the tests that need the assets. A user's clone without
// ../shared still skips them and says why.
#include <cstdlib>
#include <filesystem>
#include <cstring>

namespace snell::test {

inline bool assets_required() {
  const char* v = std::getenv("SNELL_REQUIRE_ASSETS");
  return v && std::strcmp(v, "1") == 0;
}

} // namespace snell::test

// In a gtest body or SetUp(): skip, or fail when assets are required, with the reason.
#define SNELL_ASSETS_MISSING(message)                                              \
  do {                                                                             \
    if (::snell::test::assets_required()) FAIL() << message << " (SNELL_REQUIRE_ASSETS=1)"; \
    GTEST_SKIP() << message;                                                       \
  } while (0)

// Skips the test (with the path in the message) when an assets folder is
// missing; fails it instead under SNELL_REQUIRE_ASSETS=1 (CI).
#define SNELL_REQUIRE_ASSET_DIR(dir)                                                              \
  do {                                                                                            \
    if (!std::filesystem::is_directory(dir))                                                      \
      SNELL_ASSETS_MISSING("shared assets folder missing: "                                       \
                           << (dir).string() << " (set SNELL_ASSETS_DIR or the CMake cache var SNELL_ASSETS_DIR)"); \
  } while (0)
