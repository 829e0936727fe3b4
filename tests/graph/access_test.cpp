// The access table against the Vulkan synchronization2 meaning of each access.
#include "graph_test_util.hpp"

namespace snell::graph::test {
namespace {

TEST(GraphAccess, RowsMatchSpec) {
  const AccessInfo& sv = access_info(Access::SampledVertex);
  EXPECT_EQ(sv.stage, kVert);
  EXPECT_EQ(sv.access, kSampled);
  EXPECT_EQ(sv.layout, kReadL);
  EXPECT_EQ(sv.image_usage, VkImageUsageFlags{VK_IMAGE_USAGE_SAMPLED_BIT});
  EXPECT_FALSE(sv.writes);

  const AccessInfo& sw = access_info(Access::StorageImageWriteCompute);
  EXPECT_EQ(sw.stage, kComp);
  EXPECT_EQ(sw.access, kStorageW);
  EXPECT_EQ(sw.layout, kGeneral);
  EXPECT_TRUE(sw.writes);

  const AccessInfo& ds = access_info(Access::DepthStencilRead);
  EXPECT_EQ(ds.stage, kDepth);
  EXPECT_EQ(ds.layout, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
  EXPECT_FALSE(ds.writes);

  const AccessInfo& ub = access_info(Access::UniformBufferRead);
  EXPECT_EQ(ub.stage, kVert | kFrag | kComp);
  EXPECT_EQ(ub.access, VkAccessFlags2{VK_ACCESS_2_UNIFORM_READ_BIT});
  EXPECT_TRUE(ub.is_buffer);
  EXPECT_FALSE(ub.is_image);

  const AccessInfo& ts = access_info(Access::TransferSrc);
  EXPECT_TRUE(ts.is_image && ts.is_buffer);
  EXPECT_EQ(ts.layout, kXferSrcL);

  EXPECT_EQ(access_info(Access::Present).layout, kPresentL);
  EXPECT_TRUE(access_info(Access::ColorAttachmentReadWrite).loads);
  EXPECT_FALSE(access_info(Access::ColorAttachmentWrite).loads);
}

TEST(GraphAccess, TableIsConsistent) {
  for (uint32_t i = 0; i < kAccessCount; ++i) {
    const auto a = static_cast<Access>(i);
    const AccessInfo& info = access_info(a);
    SCOPED_TRACE(info.name);
    EXPECT_TRUE(info.is_image || info.is_buffer);
    // The writes flag agrees with the write bits of the access mask.
    EXPECT_EQ(info.writes, write_access_bits(info.access) != 0);
    // Images always have a real layout; buffer-only accesses have none.
    if (info.is_image) { EXPECT_NE(info.layout, kUndef); }
    if (!info.is_image) { EXPECT_EQ(info.layout, kUndef); }
    if (info.is_image && a != Access::Present) { EXPECT_NE(info.image_usage, 0u); }
    if (info.is_buffer) { EXPECT_NE(info.buffer_usage, 0u); }
    if (info.loads) { EXPECT_TRUE(info.writes); }
  }
}

TEST(GraphAccess, FlagNames) {
  EXPECT_EQ(stage_string(kComp | kFrag), "FRAGMENT_SHADER|COMPUTE_SHADER");
  EXPECT_EQ(stage_string(0), "NONE");
  EXPECT_EQ(access_string(kStorageW | kSampled), "SHADER_SAMPLED_READ|SHADER_STORAGE_WRITE");
  EXPECT_EQ(layout_string(kReadL), "SHADER_READ_ONLY_OPTIMAL");
  EXPECT_EQ(image_usage_string(VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT), "SAMPLED|STORAGE");
}

} // namespace
} // namespace snell::graph::test
