// Physical-slot pooling of transients and the aliasing barrier.
#include "graph_test_util.hpp"

namespace snell::graph::test {
namespace {

using A = Access;
using Bars = std::vector<ImageBarrier>;

const ImageDesc kDesc{VK_FORMAT_R16G16B16A16_SFLOAT, 8, 8};

TEST(GraphPooling, DisjointLifetimesShareOverlappingDoNot) {
  Graph g;
  auto a = g.create_image("a", kDesc);
  auto b = g.create_image("b", kDesc);
  auto c = g.create_image("c", kDesc);
  auto d = g.create_image("d", ImageDesc{VK_FORMAT_R8_UNORM, 8, 8});  // other desc
  auto out = g.import_image("out", kDesc, {}, {}, true);
  auto p0 = g.add_pass("p0", QueueType::Graphics);
  auto p1 = g.add_pass("p1", QueueType::Graphics);
  auto p2 = g.add_pass("p2", QueueType::Graphics);
  auto p3 = g.add_pass("p3", QueueType::Graphics);
  a = p0.write(a, A::ColorAttachmentWrite);
  p1.read(a, A::SampledFragment);
  b = p1.write(b, A::ColorAttachmentWrite);
  p2.read(b, A::SampledFragment);
  c = p2.write(c, A::StorageImageWriteCompute);
  p3.read(c, A::SampledFragment);
  p3.write(out, A::ColorAttachmentWrite);
  p3.write(d, A::ColorAttachmentWrite);

  const CompiledGraph cg = g.compile();
  // Lifetimes: a [0,1], b [1,2], c [2,3], d [3,3].
  EXPECT_EQ(cg.images[a.index].slot, 0u);
  EXPECT_EQ(cg.images[b.index].slot, 1u);  // overlaps a at position 1
  EXPECT_EQ(cg.images[c.index].slot, 0u);  // a ended at 1 < 2
  EXPECT_EQ(cg.images[d.index].slot, 2u);  // free slot 0 has another desc
  EXPECT_EQ(cg.images[out.index].slot, kNoSlot);
  ASSERT_EQ(cg.image_slots.size(), 3u);
  EXPECT_EQ(cg.image_slots[0].images, (std::vector<uint32_t>{a.index, c.index}));
  EXPECT_EQ(cg.image_slots[0].ordinal, 0u);
  EXPECT_EQ(cg.image_slots[1].ordinal, 1u);
  EXPECT_EQ(cg.image_slots[2].ordinal, 0u);
  EXPECT_EQ(cg.image_slots[0].usage, VkImageUsageFlags{VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT});
  // b's first use has nothing before it; c's must wait for a's last access (fragment read).
  EXPECT_EQ(cg.passes[1].image_barriers,
            (Bars{ib(a.index, one(), kColorOut, kColorW, kFrag, kSampled, kColorL, kReadL),
                  ib(b.index, one(), kNoStage, kNoAccess, kColorOut, kColorW, kUndef, kColorL)}));
  EXPECT_EQ(cg.passes[2].image_barriers,
            (Bars{ib(b.index, one(), kColorOut, kColorW, kFrag, kSampled, kColorL, kReadL),
                  ib(c.index, one(), kFrag, kNoAccess, kComp, kStorageW, kUndef, kGeneral)}));
}

TEST(GraphPooling, AliasWaitsForPreviousOccupantsWrite) {
  Graph g;
  auto a = g.create_image("a", kDesc);
  auto b = g.create_image("b", kDesc);
  auto out = g.import_image("out", kDesc, {}, {}, true);
  auto p0 = g.add_pass("p0", QueueType::Compute);
  auto p1 = g.add_pass("p1", QueueType::Graphics);
  auto p2 = g.add_pass("p2", QueueType::Graphics);
  a = p0.write(a, A::StorageImageWriteCompute);
  p0.side_effect();  // a is written and never read
  b = p1.write(b, A::ColorAttachmentWrite);
  p2.read(b, A::SampledFragment);
  p2.write(out, A::ColorAttachmentWrite);
  const CompiledGraph cg = g.compile();
  EXPECT_EQ(cg.images[a.index].slot, cg.images[b.index].slot);
  EXPECT_EQ(cg.passes[1].image_barriers,
            (Bars{ib(b.index, one(), kComp, kStorageW, kColorOut, kColorW, kUndef, kColorL)}));
}

TEST(GraphPooling, BuffersPoolToo) {
  Graph g;
  auto x = g.create_buffer("x", BufferDesc{256});
  auto y = g.create_buffer("y", BufferDesc{256});
  auto z = g.create_buffer("z", BufferDesc{512});
  auto out = g.import_buffer("out", BufferDesc{256}, {}, {}, true);
  auto p0 = g.add_pass("p0", QueueType::Compute);
  auto p1 = g.add_pass("p1", QueueType::Compute);
  auto p2 = g.add_pass("p2", QueueType::Compute);
  x = p0.write(x, A::StorageBufferWriteCompute);
  p1.read(x, A::StorageBufferReadCompute);
  y = p1.write(y, A::StorageBufferWriteCompute);
  z = p1.write(z, A::StorageBufferWriteCompute);
  p2.read(y, A::StorageBufferReadCompute);
  p2.read(z, A::UniformBufferRead);
  p2.write(out, A::StorageBufferWriteCompute);
  const CompiledGraph cg = g.compile();
  // x [0,1] and y [1,2] overlap; z has another size.
  EXPECT_NE(cg.buffers[x.index].slot, cg.buffers[y.index].slot);
  EXPECT_EQ(cg.buffer_slots.size(), 3u);
  EXPECT_EQ(cg.buffers[z.index].usage,
            VkBufferUsageFlags{VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT});
}

} // namespace
} // namespace snell::graph::test
