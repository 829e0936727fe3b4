// FftPass rejects impossible sizes with snell::Error naming the value.
#include "engine/core/error.hpp"
#include "passes/fft_pass.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <string>

namespace snell::test {
namespace {

class FftErrors : public VulkanTest {};

TEST_F(FftErrors, ImpossibleSizesThrowBadInputWithTheValue) {
  for (uint32_t n : {100u, 8u, 8192u, 0u, 1u}) {
    try {
      passes::FftPass fft(ctx(), n);
      ADD_FAILURE() << "n = " << n << " accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput) << e.what();
      EXPECT_NE(std::string(e.what()).find("n = " + std::to_string(n)), std::string::npos) << e.what();
    }
  }
}

// 4096 is in the accepted range but needs 64 KiB of shared memory (one field
// too: two lines per invocation): Unsupported on a device with less (lavapipe:
// 32 KiB), naming the limit; unsupported_reason says the same up front.
TEST_F(FftErrors, OverDeviceLimitIsUnsupportedNamingTheLimit) {
  if (ctx().properties().limits.maxComputeSharedMemorySize >= 4096u * 16u) GTEST_SKIP() << "device has 64 KiB";
  for (uint32_t fields : {1u, 2u}) {
    EXPECT_NE(passes::FftPass::unsupported_reason(ctx(), 4096, fields).find("maxComputeSharedMemorySize"),
              std::string::npos) << fields;
    EXPECT_EQ(passes::FftPass::unsupported_reason(ctx(), 2048, fields), "") << fields;
    try {
      passes::FftPass fft(ctx(), 4096, fields);
      ADD_FAILURE() << "n = 4096 accepted, fields = " << fields;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Unsupported) << e.what();
      EXPECT_NE(std::string(e.what()).find("maxComputeSharedMemorySize"), std::string::npos) << e.what();
    }
  }
}

TEST_F(FftErrors, TooSmallBufferOrBadLayersIsBadInput) {
  passes::FftPass fft(ctx(), 64);
  graph::Graph g;
  auto small = g.create_buffer("x", {64 * 64 * 16 - 16});
  EXPECT_THROW(fft.add(g, small, 1, true), Error);
  auto ok = g.create_buffer("z", {2 * 64 * 64 * 16});
  EXPECT_THROW(fft.add(g, ok, 3, true), Error);
  EXPECT_THROW(fft.add(g, ok, 0, true), Error);
  try {
    fft.add(g, small, 1, true, "named");
    ADD_FAILURE() << "small buffer accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'x'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("65536"), std::string::npos) << e.what();
  }
}

TEST_F(FftErrors, FieldsPerElementOtherThanOneOrTwoIsBadInput) {
  EXPECT_THROW(passes::FftPass(ctx(), 64, 3), Error);
  EXPECT_THROW(passes::FftPass(ctx(), 64, 0), Error);
}

} // namespace
} // namespace snell::test
