// Per-subresource barriers: cube faces, mip chains, compute -> graphics, depth load.
#include "graph_test_util.hpp"

namespace snell::graph::test {
namespace {

using A = Access;
using Names = std::vector<std::string>;
using Bars = std::vector<ImageBarrier>;

const ImageDesc kOut{VK_FORMAT_R8G8B8A8_UNORM, 4, 4};

TEST(GraphBarriers, CubeFacesThenWholeCubeSampled) {
  Graph g;
  const ImageDesc cube{VK_FORMAT_R16G16B16A16_SFLOAT, 16, 16, 6, 1, VK_SAMPLE_COUNT_1_BIT, true};
  auto env = g.create_image("env", cube);
  auto out = g.import_image("out", kOut, {}, {}, true);
  for (uint32_t f = 0; f < 6; ++f) {
    auto p = g.add_pass(fmt::format("face{}", f), QueueType::Graphics);
    env = p.write(env, A::ColorAttachmentWrite, Subresource{0, 1, f, 1});
  }
  auto sample = g.add_pass("sample", QueueType::Graphics);
  sample.read(env, A::SampledFragment);
  sample.write(out, A::ColorAttachmentWrite);

  const CompiledGraph cg = g.compile();
  EXPECT_EQ(order_names(cg), (Names{"face0", "face1", "face2", "face3", "face4", "face5", "sample"}));
  for (uint32_t f = 0; f < 6; ++f)
    EXPECT_EQ(cg.passes[f].image_barriers,
              (Bars{ib(env.index, one(0, f), kNoStage, kNoAccess, kColorOut, kColorW, kUndef, kColorL)}))
        << "face " << f;
  // One merged transition of all six faces.
  EXPECT_EQ(cg.passes[6].image_barriers,
            (Bars{ib(env.index, Subresource{0, 1, 0, 6}, kColorOut, kColorW, kFrag, kSampled, kColorL, kReadL),
                  ib(out.index, one(), kNoStage, kNoAccess, kColorOut, kColorW, kUndef, kColorL)}));
  EXPECT_EQ(cg.images[env.index].usage,
            VkImageUsageFlags{VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT});
}

TEST(GraphBarriers, ReadingOneFaceKeepsOnlyItsWriter) {
  Graph g;
  const ImageDesc cube{VK_FORMAT_R16G16B16A16_SFLOAT, 16, 16, 6, 1, VK_SAMPLE_COUNT_1_BIT, true};
  auto env = g.create_image("env", cube);
  auto out = g.import_image("out", kOut, {}, {}, true);
  for (uint32_t f = 0; f < 6; ++f)
    env = g.add_pass(fmt::format("face{}", f), QueueType::Graphics)
              .write(env, A::ColorAttachmentWrite, Subresource{0, 1, f, 1});
  auto sample = g.add_pass("sample", QueueType::Graphics);
  sample.read(env, A::SampledFragment, one(0, 3));
  sample.write(out, A::ColorAttachmentWrite);
  const CompiledGraph cg = g.compile();
  EXPECT_EQ(order_names(cg), (Names{"face3", "sample"}));
  EXPECT_EQ(cg.culled, (Names{"face0", "face1", "face2", "face4", "face5"}));
}

TEST(GraphBarriers, MipChainGeneration) {
  Graph g;
  const ImageDesc desc{VK_FORMAT_R16G16B16A16_SFLOAT, 16, 16, 1, 5};
  auto bloom = g.create_image("bloom", desc);
  auto out = g.import_image("out", kOut, {}, {}, true);
  bloom = g.add_pass("mip0", QueueType::Graphics).write(bloom, A::ColorAttachmentWrite, one(0));
  for (uint32_t m = 1; m < 5; ++m) {
    auto p = g.add_pass(fmt::format("mip{}", m), QueueType::Graphics);
    p.read(bloom, A::SampledFragment, one(m - 1));
    bloom = p.write(bloom, A::ColorAttachmentWrite, one(m));
  }
  auto use = g.add_pass("use", QueueType::Graphics);
  use.read(bloom, A::SampledFragment);
  use.write(out, A::ColorAttachmentWrite);

  const CompiledGraph cg = g.compile();
  EXPECT_EQ(order_names(cg), (Names{"mip0", "mip1", "mip2", "mip3", "mip4", "use"}));
  const uint32_t b = bloom.index;
  EXPECT_EQ(cg.passes[0].image_barriers,
            (Bars{ib(b, one(0), kNoStage, kNoAccess, kColorOut, kColorW, kUndef, kColorL)}));
  for (uint32_t m = 1; m < 5; ++m)
    EXPECT_EQ(cg.passes[m].image_barriers,
              (Bars{ib(b, one(m - 1), kColorOut, kColorW, kFrag, kSampled, kColorL, kReadL),
                    ib(b, one(m), kNoStage, kNoAccess, kColorOut, kColorW, kUndef, kColorL)}))
        << "mip " << m;
  // Mips 0..3 are already sampled-readable in the fragment stage: only mip 4 needs a barrier.
  EXPECT_EQ(cg.passes[5].image_barriers,
            (Bars{ib(b, one(4), kColorOut, kColorW, kFrag, kSampled, kColorL, kReadL),
                  ib(out.index, one(), kNoStage, kNoAccess, kColorOut, kColorW, kUndef, kColorL)}));
}

TEST(GraphBarriers, ComputeStorageWriteThenVertexSampled) {
  Graph h;
  auto height = h.create_image("height", ImageDesc{VK_FORMAT_R32_SFLOAT, 64, 64});
  auto out2 = h.import_image("out", kOut, {}, {}, true);
  auto sim2 = h.add_pass("sim", QueueType::Compute);
  auto draw2 = h.add_pass("draw", QueueType::Graphics);
  auto shade2 = h.add_pass("shade", QueueType::Graphics);
  height = sim2.write(height, A::StorageImageWriteCompute);
  draw2.read(height, A::SampledVertex);
  out2 = draw2.write(out2, A::ColorAttachmentWrite);
  shade2.read(height, A::SampledFragment);
  out2 = shade2.write(out2, A::ColorAttachmentReadWrite);

  const CompiledGraph cg = h.compile();
  EXPECT_EQ(order_names(cg), (Names{"sim", "draw", "shade"}));
  EXPECT_EQ(pass_named(cg, "sim").image_barriers,
            (Bars{ib(height.index, one(), kNoStage, kNoAccess, kComp, kStorageW, kUndef, kGeneral)}));
  EXPECT_EQ(pass_named(cg, "draw").image_barriers,
            (Bars{ib(height.index, one(), kComp, kStorageW, kVert, kSampled, kGeneral, kReadL),
                  ib(out2.index, one(), kNoStage, kNoAccess, kColorOut, kColorW, kUndef, kColorL)}));
  // height: the transition happened before the vertex stage only; the fragment reader chains on it.
  // out: blend (read+write) after write: a write-after-write barrier, no layout change.
  EXPECT_EQ(pass_named(cg, "shade").image_barriers,
            (Bars{ib(height.index, one(), kVert, kNoAccess, kFrag, kSampled, kReadL, kReadL),
                  ib(out2.index, one(), kColorOut, kColorW, kColorOut,
                     VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | kColorW, kColorL, kColorL)}));
}

TEST(GraphBarriers, DepthLoadDependsOnPrepass) {
  Graph g;
  auto depth = g.create_image("depth", ImageDesc{VK_FORMAT_D32_SFLOAT, 8, 8});
  auto out = g.import_image("out", kOut, {}, {}, true);
  auto pre = g.add_pass("prepass", QueueType::Graphics);
  auto main = g.add_pass("main", QueueType::Graphics);
  depth = pre.write(depth, A::DepthStencilWrite);
  main.read(depth, A::DepthStencilWrite);  // load: keeps the prepass
  depth = main.write(depth, A::DepthStencilWrite);
  main.write(out, A::ColorAttachmentWrite);
  const CompiledGraph cg = g.compile();
  EXPECT_EQ(order_names(cg), (Names{"prepass", "main"}));
  const VkAccessFlags2 ds =
      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  const VkImageLayout dl = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  EXPECT_EQ(pass_named(cg, "main").image_barriers,
            (Bars{ib(depth.index, one(), kDepth, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, kDepth, ds, dl, dl),
                  ib(out.index, one(), kNoStage, kNoAccess, kColorOut, kColorW, kUndef, kColorL)}));

  // Without the load declaration the prepass result is overwritten unread: culled.
  Graph h;
  auto d2 = h.create_image("depth", ImageDesc{VK_FORMAT_D32_SFLOAT, 8, 8});
  auto o2 = h.import_image("out", kOut, {}, {}, true);
  d2 = h.add_pass("prepass", QueueType::Graphics).write(d2, A::DepthStencilWrite);
  auto m2 = h.add_pass("main", QueueType::Graphics);
  m2.write(d2, A::DepthStencilWrite);
  m2.write(o2, A::ColorAttachmentWrite);
  EXPECT_EQ(h.compile().culled, (Names{"prepass"}));
}

TEST(GraphBarriers, ComputeQueueMasksGraphicsStages) {
  Graph g;
  auto params = g.import_buffer("params", BufferDesc{256}, ExternalState{}, ExternalState{}, false);
  auto data = g.create_buffer("data", BufferDesc{1024});
  auto out = g.import_buffer("out", BufferDesc{1024}, {}, {}, true);
  auto upload = g.add_pass("upload", QueueType::Transfer);
  auto sim = g.add_pass("sim", QueueType::Compute);
  params = upload.write(params, A::TransferDst);
  data = upload.write(data, A::TransferDst);
  sim.read(params, A::UniformBufferRead);  // vertex|fragment|compute: only compute applies here
  sim.read(data, A::StorageBufferReadCompute);
  sim.write(out, A::StorageBufferWriteCompute);
  const CompiledGraph cg = g.compile();
  EXPECT_EQ(pass_named(cg, "sim").buffer_barriers,
            (std::vector{bb(params.index, kXfer, kXferW, kComp, VK_ACCESS_2_UNIFORM_READ_BIT),
                         bb(data.index, kXfer, kXferW, kComp, VK_ACCESS_2_SHADER_STORAGE_READ_BIT)}));
}

} // namespace
} // namespace snell::graph::test
