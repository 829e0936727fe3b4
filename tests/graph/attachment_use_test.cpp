// graph::attachment_use: which pass may clear (or not load) an attachment and
// which need not store it, from the compiled lifetimes.
#include "graph_test_util.hpp"

namespace snell::graph::test {
namespace {

using A = Access;
const ImageDesc kColor{VK_FORMAT_R16G16B16A16_SFLOAT, 8, 8};
const ImageDesc kDepth{VK_FORMAT_D32_SFLOAT, 8, 8};

uint32_t position(const CompiledGraph& cg, const std::string& name) {
  for (uint32_t i = 0; i < cg.passes.size(); ++i)
    if (cg.passes[i].name == name) return i;
  ADD_FAILURE() << "no pass " << name;
  return 0;
}

// opaque and water write the scene depth, background tests against it, and
// the HDR target goes on to a sampled read. The depth is a transient: the
// first writer clears it, the last user need not store it.
TEST(AttachmentUse, SharedDepthIsClearedFirstAndStoredUntilItsLastUse) {
  Graph g;
  auto depth = g.create_image("scene_depth", kDepth);
  auto hdr = g.create_image("hdr", kColor);
  auto out = g.import_image("display", kColor, {}, ExternalState{kFrag, kSampled, kReadL}, true);
  auto opaque = g.add_pass("opaque", QueueType::Graphics);
  hdr = opaque.write(hdr, A::ColorAttachmentWrite);
  depth = opaque.write(depth, A::DepthStencilWrite);
  auto water = g.add_pass("water", QueueType::Graphics);
  hdr = water.write(hdr, A::ColorAttachmentReadWrite);
  depth = water.write(depth, A::DepthStencilWrite);  // tests against the opaque depth and writes its own
  auto background = g.add_pass("background", QueueType::Graphics);
  background.read(depth, A::DepthStencilRead);
  hdr = background.write(hdr, A::ColorAttachmentReadWrite);
  auto tonemap = g.add_pass("tonemap", QueueType::Graphics);
  tonemap.read(hdr, A::SampledFragment);
  out = tonemap.write(out, A::ColorAttachmentWrite);
  const CompiledGraph cg = g.compile();

  const auto use = [&](const char* pass, ImageHandle h) { return attachment_use(cg, position(cg, pass), h.index); };
  EXPECT_TRUE(use("opaque", depth).first);
  EXPECT_FALSE(use("opaque", depth).last);
  EXPECT_FALSE(use("water", depth).first);
  EXPECT_FALSE(use("water", depth).last);
  EXPECT_FALSE(use("background", depth).first);
  EXPECT_TRUE(use("background", depth).last);
  EXPECT_EQ(use("opaque", depth).load(VK_ATTACHMENT_LOAD_OP_CLEAR), VK_ATTACHMENT_LOAD_OP_CLEAR);
  EXPECT_EQ(use("water", depth).load(VK_ATTACHMENT_LOAD_OP_CLEAR), VK_ATTACHMENT_LOAD_OP_LOAD);
  EXPECT_EQ(use("water", depth).store(), VK_ATTACHMENT_STORE_OP_STORE);
  EXPECT_EQ(use("background", depth).store(), VK_ATTACHMENT_STORE_OP_DONT_CARE);
  // The imported display has contents from outside and is read outside: load and store.
  EXPECT_FALSE(use("tonemap", out).first);
  EXPECT_FALSE(use("tonemap", out).last);
}

TEST(AttachmentUse, WithoutTheOpaquePassTheWaterClearsTheDepth) {
  Graph g;
  auto depth = g.create_image("scene_depth", kDepth);
  auto hdr = g.create_image("hdr", kColor);
  auto readback = g.import_image("readback", kColor, {}, ExternalState{kXfer, kXferR, kXferSrcL}, true);
  auto water = g.add_pass("water", QueueType::Graphics);
  hdr = water.write(hdr, A::ColorAttachmentWrite);
  depth = water.write(depth, A::DepthStencilWrite);
  auto background = g.add_pass("background", QueueType::Graphics);
  background.read(depth, A::DepthStencilRead);
  hdr = background.write(hdr, A::ColorAttachmentReadWrite);
  auto copy = g.add_pass("copy", QueueType::Transfer);
  copy.read(hdr, A::TransferSrc);
  readback = copy.write(readback, A::TransferDst);
  const CompiledGraph cg = g.compile();
  const auto w = attachment_use(cg, position(cg, "water"), depth.index);
  EXPECT_TRUE(w.first);
  EXPECT_FALSE(w.last);
  EXPECT_TRUE(attachment_use(cg, position(cg, "water"), hdr.index).first);
  EXPECT_FALSE(attachment_use(cg, position(cg, "background"), hdr.index).last);  // the copy reads it
}

} // namespace
} // namespace snell::graph::test
