// History resources and imported outputs with final-state barriers.
#include "graph_test_util.hpp"

namespace snell::graph::test {
namespace {

using A = Access;
using Names = std::vector<std::string>;
using Bars = std::vector<ImageBarrier>;

const ImageDesc kImg{VK_FORMAT_R16G16B16A16_SFLOAT, 8, 8};

TEST(GraphHistory, ReadV0WithoutWriterAndKeepWriterOfLastVersion) {
  for (bool final_layout : {false, true}) {
    Graph g;
    // The previous frame left it sampled in the fragment stage.
    auto hist = g.import_history("taa_history", kImg, ExternalState{kFrag, kSampled, kReadL},
                                 final_layout ? ExternalState{kFrag, kSampled, kReadL} : ExternalState{});
    auto color = g.create_image("color", kImg);
    auto resolved = g.create_image("resolved", kImg);
    auto draw = g.add_pass("draw", QueueType::Graphics);
    auto taa = g.add_pass("taa", QueueType::Graphics);
    auto copy = g.add_pass("copy_history", QueueType::Transfer);
    color = draw.write(color, A::ColorAttachmentWrite);
    taa.read(hist, A::SampledFragment);  // version 0: last frame's content, no writer
    taa.read(color, A::SampledFragment);
    resolved = taa.write(resolved, A::ColorAttachmentWrite);
    copy.read(resolved, A::TransferSrc);
    hist = copy.write(hist, A::TransferDst);  // nothing reads it this frame: kept for the next

    const CompiledGraph cg = g.compile();
    EXPECT_EQ(order_names(cg), (Names{"draw", "taa", "copy_history"}));
    EXPECT_TRUE(cg.culled.empty());
    EXPECT_TRUE(cg.images[hist.index].history);
    EXPECT_EQ(cg.images[hist.index].slot, kNoSlot);
    // Read after the previous frame's read in the same layout: no barrier on the history.
    EXPECT_EQ(pass_named(cg, "taa").image_barriers,
              (Bars{ib(color.index, one(), kColorOut, kColorW, kFrag, kSampled, kColorL, kReadL),
                    ib(resolved.index, one(), kNoStage, kNoAccess, kColorOut, kColorW, kUndef, kColorL)}));
    // Overwrite after the fragment reads (this frame's and the previous frame's): WAR + transition.
    EXPECT_EQ(pass_named(cg, "copy_history").image_barriers,
              (Bars{ib(hist.index, one(), kFrag, kNoAccess, kXfer, kXferW, kReadL, kXferDstL),
                    ib(resolved.index, one(), kColorOut, kColorW, kXfer, kXferR, kColorL, kXferSrcL)}));
    if (final_layout) {
      EXPECT_EQ(cg.final_image_barriers,
                (Bars{ib(hist.index, one(), kXfer, kXferW, kFrag, kSampled, kXferDstL, kReadL)}));
    } else {
      EXPECT_TRUE(cg.final_image_barriers.empty());
      // Where the frame left it: next frame's initial state.
      EXPECT_EQ(cg.images[hist.index].final_state, (ExternalState{kXfer, kXferW, kXferDstL}));
    }
  }
}

TEST(GraphHistory, WithoutAWriteThisFrameNothingIsKept) {
  Graph g;
  auto hist = g.import_history("hist", kImg, ExternalState{kFrag, kSampled, kReadL});
  auto tmp = g.create_image("tmp", kImg);
  auto p = g.add_pass("peek", QueueType::Graphics);
  p.read(hist, A::SampledFragment);
  p.write(tmp, A::ColorAttachmentWrite);
  EXPECT_EQ(g.compile().culled, (Names{"peek"}));
}

TEST(GraphImport, OutputCapturedThenPresented) {
  Graph g;
  const ImageDesc sw{VK_FORMAT_B8G8R8A8_SRGB, 8, 8};
  // Acquired swapchain image: wait stage color output, contents discarded.
  auto swap = g.import_image("swapchain", sw, ExternalState{kColorOut, kNoAccess, kUndef}, present_final(), true);
  auto readback = g.import_buffer("readback", BufferDesc{8 * 8 * 4}, ExternalState{},
                                  ExternalState{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT}, true);
  auto draw = g.add_pass("draw", QueueType::Graphics);
  auto capture = g.add_pass("capture", QueueType::Graphics);
  swap = draw.write(swap, A::ColorAttachmentWrite);
  capture.read(swap, A::TransferSrc);
  capture.write(readback, A::TransferDst);

  const CompiledGraph cg = g.compile();
  EXPECT_EQ(order_names(cg), (Names{"draw", "capture"}));
  // The acquire semaphore waits at color output: the transition chains on that stage.
  EXPECT_EQ(pass_named(cg, "draw").image_barriers,
            (Bars{ib(swap.index, one(), kColorOut, kNoAccess, kColorOut, kColorW, kUndef, kColorL)}));
  EXPECT_EQ(pass_named(cg, "capture").image_barriers,
            (Bars{ib(swap.index, one(), kColorOut, kColorW, kXfer, kXferR, kColorL, kXferSrcL)}));
  EXPECT_TRUE(pass_named(cg, "capture").buffer_barriers.empty());
  EXPECT_EQ(cg.final_image_barriers,
            (Bars{ib(swap.index, one(), kXfer, kNoAccess, kNoStage, kNoAccess, kXferSrcL, kPresentL)}));
  EXPECT_EQ(cg.final_buffer_barriers,
            (std::vector{bb(readback.index, kXfer, kXferW, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT)}));
  EXPECT_TRUE(cg.images[swap.index].imported);
  EXPECT_EQ(cg.images[swap.index].usage,
            VkImageUsageFlags{VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
}

TEST(GraphImport, PersistentTextureNeedsNoBarrier) {
  Graph g;
  auto envmap = g.import_image("envmap", kImg, ExternalState{kNoStage, kNoAccess, kReadL},
                               ExternalState{kNoStage, kNoAccess, kReadL}, false);
  auto out = g.import_image("out", kImg, {}, {}, true);
  auto sky = g.add_pass("sky", QueueType::Graphics);
  sky.read(envmap, A::SampledFragment);
  sky.write(out, A::ColorAttachmentWrite);
  const CompiledGraph cg = g.compile();
  EXPECT_EQ(cg.passes[0].image_barriers,
            (Bars{ib(out.index, one(), kNoStage, kNoAccess, kColorOut, kColorW, kUndef, kColorL)}));
  EXPECT_TRUE(cg.final_image_barriers.empty());
}

// A texture sampled every frame, declared with its real stage and access both
// before and after: read after read in one layout needs no barrier at either end.
TEST(GraphImport, PersistentSampledTextureWithStagesNeedsNoFinalBarrier) {
  Graph g;
  const ExternalState sampled{VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, kReadL};
  auto envmap = g.import_image("envmap", kImg, sampled, sampled, false);
  auto out = g.import_image("out", kImg, {}, {}, true);
  auto sky = g.add_pass("sky", QueueType::Graphics);
  sky.read(envmap, A::SampledFragment);
  sky.write(out, A::ColorAttachmentWrite);
  const CompiledGraph cg = g.compile();
  EXPECT_EQ(cg.passes[0].image_barriers,
            (Bars{ib(out.index, one(), kNoStage, kNoAccess, kColorOut, kColorW, kUndef, kColorL)}));
  EXPECT_TRUE(cg.final_image_barriers.empty());
}

} // namespace
} // namespace snell::graph::test

namespace snell::graph::test {
namespace {

// Bind at import: the Vulkan object given to import_* comes back from the
// graph for the executor; a transient or an import without one has none.
TEST(GraphImport, PhysicalObjectsBoundAtImport) {
  Graph g;
  const auto img = reinterpret_cast<VkImage>(uintptr_t(0x1234));
  const auto buf = reinterpret_cast<VkBuffer>(uintptr_t(0x5678));
  auto a = g.import_image("a", kImg, {}, {}, true, img);
  auto b = g.import_buffer("b", {64}, {}, {}, true, buf);
  auto c = g.import_image("c", kImg, {}, {}, true);
  auto h = g.import_history("h", kImg, {}, {}, img);
  auto t = g.create_image("t", kImg);
  EXPECT_EQ(g.image_physical(a.index), img);
  EXPECT_EQ(g.buffer_physical(b.index), buf);
  EXPECT_EQ(g.image_physical(c.index), VkImage(VK_NULL_HANDLE));
  EXPECT_EQ(g.image_physical(h.index), img);
  EXPECT_EQ(g.image_physical(t.index), VkImage(VK_NULL_HANDLE));
}

} // namespace
} // namespace snell::graph::test

namespace snell::graph::test {
namespace {

TEST(GraphSizes, RelativeToTheOutputExtent) {
  Graph g;
  EXPECT_THROW(g.output_relative(VK_FORMAT_R16G16B16A16_SFLOAT), snell::Error);  // no extent yet
  g.set_output_extent(1280, 721);
  const ImageDesc full = g.output_relative(VK_FORMAT_R16G16B16A16_SFLOAT);
  EXPECT_EQ(full.width, 1280u);
  EXPECT_EQ(full.height, 721u);
  const ImageDesc half = g.output_relative(VK_FORMAT_D32_SFLOAT, 0.5, VK_SAMPLE_COUNT_4_BIT);
  EXPECT_EQ(half.width, 640u);
  EXPECT_EQ(half.height, 361u);  // 360.5 rounds up
  EXPECT_EQ(half.samples, VK_SAMPLE_COUNT_4_BIT);
  EXPECT_EQ(g.output_relative(VK_FORMAT_R8_UNORM, 1e-6).width, 1u);  // never 0
  EXPECT_THROW(g.output_relative(VK_FORMAT_R8_UNORM, 0.0), snell::Error);
  // A relative description is an ordinary one: it pools with an absolute twin.
  EXPECT_EQ(half, (ImageDesc{VK_FORMAT_D32_SFLOAT, 640, 361, 1, 1, VK_SAMPLE_COUNT_4_BIT}));
}

} // namespace
} // namespace snell::graph::test
