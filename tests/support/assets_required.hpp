#pragma once
// SNELL_REQUIRE_ASSETS=1 (set by .ci/run, where ../shared is always present)
// turns a missing shared-assets folder from a skip into a failure, so CI can
// never pass without the tests that need the assets. A user's clone without
// ../shared still skips them and says why.
#include <cstdlib>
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
