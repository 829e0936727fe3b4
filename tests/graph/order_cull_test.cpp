// Execution order, culling, DOT text, execute callbacks and determinism.
#include "graph_test_util.hpp"

#include <nlohmann/json.hpp>

namespace snell::graph::test {
namespace {

using A = Access;
using Names = std::vector<std::string>;

const ImageDesc kSmall{VK_FORMAT_R8G8B8A8_UNORM, 4, 4};

TEST(GraphOrder, LinearChainDeclaredBackwards) {
  Graph g;
  auto a = g.create_image("a", kSmall);
  auto b = g.create_image("b", kSmall);
  auto swap = g.import_image("swap", kSmall, {}, present_final(), true);
  // Declared in reverse; wired gen -> blur -> tonemap through handles.
  auto tonemap = g.add_pass("tonemap", QueueType::Graphics);
  auto blur = g.add_pass("blur", QueueType::Graphics);
  auto gen = g.add_pass("gen", QueueType::Graphics);
  a = gen.write(a, A::ColorAttachmentWrite);
  blur.read(a, A::SampledFragment);
  b = blur.write(b, A::ColorAttachmentWrite);
  tonemap.read(b, A::SampledFragment);
  tonemap.write(swap, A::ColorAttachmentWrite);

  const CompiledGraph cg = g.compile();
  EXPECT_EQ(order_names(cg), (Names{"gen", "blur", "tonemap"}));
  EXPECT_TRUE(cg.culled.empty());
  EXPECT_EQ(cg.passes[0].pass, gen.index());
  EXPECT_EQ(cg.passes[2].pass, tonemap.index());

  // a: first write (UNDEFINED), then color -> sampled.
  EXPECT_EQ(cg.passes[0].image_barriers,
            (std::vector{ib(a.index, one(), kNoStage, kNoAccess, kColorOut, kColorW, kUndef, kColorL)}));
  EXPECT_EQ(cg.passes[1].image_barriers,
            (std::vector{ib(a.index, one(), kColorOut, kColorW, kFrag, kSampled, kColorL, kReadL),
                         ib(b.index, one(), kNoStage, kNoAccess, kColorOut, kColorW, kUndef, kColorL)}));
  EXPECT_EQ(cg.passes[2].image_barriers,
            (std::vector{ib(b.index, one(), kColorOut, kColorW, kFrag, kSampled, kColorL, kReadL),
                         ib(swap.index, one(), kNoStage, kNoAccess, kColorOut, kColorW, kUndef, kColorL)}));
  EXPECT_EQ(cg.final_image_barriers,
            (std::vector{ib(swap.index, one(), kColorOut, kColorW, kNoStage, kNoAccess, kColorL, kPresentL)}));

  EXPECT_EQ(cg.images[a.index].lifetime.first, 0u);
  EXPECT_EQ(cg.images[a.index].lifetime.last, 1u);
  EXPECT_EQ(cg.images[b.index].lifetime.first, 1u);
  EXPECT_EQ(cg.images[b.index].lifetime.last, 2u);
  EXPECT_EQ(cg.images[swap.index].lifetime.first, 2u);
  EXPECT_EQ(cg.images[a.index].usage,
            VkImageUsageFlags{VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT});
}

TEST(GraphOrder, DiamondTiesFollowDeclarationOrder) {
  Graph g;
  auto x = g.create_image("x", kSmall);
  auto y = g.create_image("y", kSmall);
  auto z = g.create_image("z", kSmall);
  auto out = g.import_image("out", kSmall, {}, {}, true);
  auto pa = g.add_pass("A", QueueType::Graphics);
  auto pc = g.add_pass("C", QueueType::Graphics);  // declared before B: runs first among the ties
  auto pb = g.add_pass("B", QueueType::Graphics);
  auto pd = g.add_pass("D", QueueType::Graphics);
  x = pa.write(x, A::ColorAttachmentWrite);
  pb.read(x, A::SampledFragment);
  y = pb.write(y, A::ColorAttachmentWrite);
  pc.read(x, A::SampledFragment);
  z = pc.write(z, A::ColorAttachmentWrite);
  pd.read(y, A::SampledFragment);
  pd.read(z, A::SampledFragment);
  pd.write(out, A::ColorAttachmentWrite);

  const CompiledGraph cg = g.compile();
  EXPECT_EQ(order_names(cg), (Names{"A", "C", "B", "D"}));
  // C is the first reader of x (transition); B reads x in the same layout and stage: no barrier on x.
  EXPECT_EQ(pass_named(cg, "C").image_barriers,
            (std::vector{ib(x.index, one(), kColorOut, kColorW, kFrag, kSampled, kColorL, kReadL),
                         ib(z.index, one(), kNoStage, kNoAccess, kColorOut, kColorW, kUndef, kColorL)}));
  EXPECT_EQ(pass_named(cg, "B").image_barriers,
            (std::vector{ib(y.index, one(), kNoStage, kNoAccess, kColorOut, kColorW, kUndef, kColorL)}));
  // Empty final state: no final barrier.
  EXPECT_TRUE(cg.final_image_barriers.empty());
}

TEST(GraphOrder, ReaderOfOldVersionRunsBeforeOverwrite) {
  Graph g;
  auto x = g.create_image("x", kSmall);
  auto y = g.create_image("y", kSmall);
  auto out = g.import_image("out", kSmall, {}, {}, true);
  auto pa = g.add_pass("A", QueueType::Graphics);
  auto pw = g.add_pass("W", QueueType::Graphics);  // overwrites x, declared before its reader R
  auto pr = g.add_pass("R", QueueType::Graphics);
  auto pf = g.add_pass("F", QueueType::Graphics);
  const ImageHandle x1 = pa.write(x, A::ColorAttachmentWrite);
  const ImageHandle x2 = pw.write(x1, A::ColorAttachmentWrite);
  pr.read(x1, A::SampledFragment);
  y = pr.write(y, A::ColorAttachmentWrite);
  pf.read(x2, A::SampledFragment);
  pf.read(y, A::SampledFragment);
  pf.write(out, A::ColorAttachmentWrite);

  const CompiledGraph cg = g.compile();
  EXPECT_EQ(order_names(cg), (Names{"A", "R", "W", "F"}));
  // W waits for R's fragment read (write-after-read: execution dependency only).
  EXPECT_EQ(pass_named(cg, "W").image_barriers,
            (std::vector{ib(x.index, one(), kFrag, kNoAccess, kColorOut, kColorW, kReadL, kColorL)}));
}

// draw -> color -> blit -> target (output); debug reads color into dbg, which nothing reads.
Graph culled_graph() {
  Graph g;
  auto color = g.create_image("color", kSmall);
  auto dbg = g.create_image("dbg", kSmall);
  auto target = g.import_image("target", kSmall, {}, present_final(), true);
  auto draw = g.add_pass("draw", QueueType::Graphics);
  auto debug = g.add_pass("debug", QueueType::Graphics);
  auto blit = g.add_pass("blit", QueueType::Transfer);
  color = draw.write(color, A::ColorAttachmentWrite);
  debug.read(color, A::SampledFragment);
  debug.write(dbg, A::ColorAttachmentWrite);
  blit.read(color, A::TransferSrc);
  blit.write(target, A::TransferDst);
  return g;
}

TEST(GraphCull, UnreadPassIsCulledAndDotShowsIt) {
  const CompiledGraph cg = culled_graph().compile();
  EXPECT_EQ(order_names(cg), (Names{"draw", "blit"}));
  EXPECT_EQ(cg.culled, (Names{"debug"}));
  EXPECT_FALSE(cg.images[1].lifetime.used());  // dbg: only a culled pass touches it
  EXPECT_EQ(cg.images[1].slot, kNoSlot);

  const std::string expected = R"dot(digraph "render_graph" {
  rankdir=LR;
  node [fontname="monospace", fontsize=10];
  "p0" [shape=box, label="#0 draw\nGraphics"];
  "p2" [shape=box, label="#1 blit\nTransfer"];
  "p1" [shape=box, style=dashed, color=grey, fontcolor=grey, label="debug\nGraphics\n(culled)"];
  "i0" [shape=ellipse, label="color\n4x4 R8G8B8A8_UNORM\ntransient, slot 0"];
  "i1" [shape=ellipse, label="dbg\n4x4 R8G8B8A8_UNORM\ntransient"];
  "i2" [shape=ellipse, label="target\n4x4 R8G8B8A8_UNORM\nimported, output"];
  "p0" -> "i0" [label="ColorAttachmentWrite v0->v1"];
  "i0" -> "p2" [label="TransferSrc v1"];
  "p2" -> "i2" [label="TransferDst v0->v1"];
  "i0" -> "p1" [label="SampledFragment v1", style=dashed, color=grey];
  "p1" -> "i1" [label="ColorAttachmentWrite v0->v1", style=dashed, color=grey];
  "barriers_p0" [shape=note, label="image 'color' mip 0+1 layer 0+1: NONE/NONE -> COLOR_ATTACHMENT_OUTPUT/COLOR_ATTACHMENT_WRITE, UNDEFINED -> COLOR_ATTACHMENT_OPTIMAL\l"];
  "barriers_p0" -> "p0" [style=dotted, arrowhead=none];
  "barriers_p2" [shape=note, label="image 'color' mip 0+1 layer 0+1: COLOR_ATTACHMENT_OUTPUT/COLOR_ATTACHMENT_WRITE -> TRANSFER/TRANSFER_READ, COLOR_ATTACHMENT_OPTIMAL -> TRANSFER_SRC_OPTIMAL\limage 'target' mip 0+1 layer 0+1: NONE/NONE -> TRANSFER/TRANSFER_WRITE, UNDEFINED -> TRANSFER_DST_OPTIMAL\l"];
  "barriers_p2" -> "p2" [style=dotted, arrowhead=none];
  "final_barriers" [shape=note, label="image 'target' mip 0+1 layer 0+1: TRANSFER/TRANSFER_WRITE -> NONE/NONE, TRANSFER_DST_OPTIMAL -> PRESENT_SRC_KHR\l"];
}
)dot";
  EXPECT_EQ(to_dot(cg), expected);
}

TEST(GraphCull, SideEffectKeepsPassAndItsProducers) {
  for (bool side_effect : {false, true}) {
    Graph g;
    auto color = g.create_image("color", kSmall);
    auto draw = g.add_pass("draw", QueueType::Graphics);
    auto stamp = g.add_pass("stamp", QueueType::Graphics);  // touches nothing
    auto readback = g.add_pass("readback", QueueType::Transfer);
    color = draw.write(color, A::ColorAttachmentWrite);
    readback.read(color, A::TransferSrc);
    if (side_effect) {
      readback.side_effect();
      stamp.side_effect();
    }
    const CompiledGraph cg = g.compile();
    if (side_effect) {
      EXPECT_EQ(order_names(cg), (Names{"draw", "stamp", "readback"}));
      EXPECT_TRUE(cg.culled.empty());
    } else {
      EXPECT_TRUE(cg.passes.empty());
      EXPECT_EQ(cg.culled, (Names{"draw", "stamp", "readback"}));
    }
  }
}

TEST(GraphExecute, NoopResourcesRunCallbacksInCompiledOrder) {
  Graph g;
  std::vector<std::string> ran;
  auto buf = g.create_buffer("particles", BufferDesc{1024});
  auto out = g.import_image("out", kSmall, {}, {}, true);
  auto draw = g.add_pass("draw", QueueType::Graphics);
  auto unused = g.add_pass("unused", QueueType::Compute);
  auto sim = g.add_pass("sim", QueueType::Compute);
  buf = sim.write(buf, A::StorageBufferWriteCompute);
  draw.read(buf, A::VertexBuffer);
  out = draw.write(out, A::ColorAttachmentWrite);
  const BufferHandle b1 = buf;
  draw.execute([&](const PassResources& r, VkCommandBuffer) {
    EXPECT_EQ(r.buffer(b1), VK_NULL_HANDLE);
    ran.push_back("draw");
  });
  sim.execute([&](const PassResources&, VkCommandBuffer) { ran.push_back("sim"); });
  unused.execute([&](const PassResources&, VkCommandBuffer) { ran.push_back("unused"); });

  const CompiledGraph cg = g.compile();
  NoopResources res;
  for (const CompiledPass& p : cg.passes) g.execute_pass(p.pass, res, VK_NULL_HANDLE);
  EXPECT_EQ(ran, (Names{"sim", "draw"}));
  EXPECT_EQ(cg.culled, (Names{"unused"}));
  EXPECT_EQ(g.pass_name(sim.index()), "sim");
  EXPECT_EQ(g.pass_queue(sim.index()), QueueType::Compute);
  // The vertex read of the storage write: one buffer barrier.
  EXPECT_EQ(pass_named(cg, "draw").buffer_barriers,
            (std::vector{bb(b1.index, kComp, kStorageW, VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT,
                            VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT)}));
  EXPECT_TRUE(pass_named(cg, "sim").buffer_barriers.empty());  // first use of a transient buffer
}

TEST(GraphDeterminism, CompileTwiceGivesIdenticalJson) {
  const Graph g = culled_graph();
  const std::string a = to_json(g.compile()).dump(1);
  const std::string b = to_json(g.compile()).dump(1);
  const std::string c = to_json(culled_graph().compile()).dump(1);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
  const auto j = nlohmann::json::parse(a);
  EXPECT_EQ(j["culled"][0], "debug");
  EXPECT_EQ(j["passes"][1]["image_barriers"][0]["dst_stage"], "TRANSFER");
  EXPECT_EQ(j["final_image_barriers"][0]["new_layout"], "PRESENT_SRC_KHR");
  EXPECT_EQ(j["images"][0]["usage"], "TRANSFER_SRC|COLOR_ATTACHMENT");
}

} // namespace
} // namespace snell::graph::test
