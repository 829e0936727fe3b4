// A cube rendered a few faces a frame (objects.N.cube_map.update): the cube is
// graph history, each rendered face is copied into its layer, and the frame's
// shading samples the whole cube. Only the written layers move; the others
// keep last frame's content and layout. Also: NameScope.
#include "graph_test_util.hpp"

namespace snell::graph::test {
namespace {

using A = Access;
using Names = std::vector<std::string>;
using Bars = std::vector<ImageBarrier>;

const ImageDesc kCube{VK_FORMAT_R32G32B32A32_SFLOAT, 16, 16, 6, 1, VK_SAMPLE_COUNT_1_BIT, true};
const ImageDesc kFace{VK_FORMAT_R32G32B32A32_SFLOAT, 16, 16};
const ExternalState kSampledState{kFrag, kSampled, kReadL};

// Declares one frame: faces `faces` rendered and copied, then a pass sampling the cube.
CompiledGraph frame(const std::vector<uint32_t>& faces, ExternalState initial, uint32_t& cube_index) {
  Graph g;
  auto cube = g.import_history("cube", kCube, initial, kSampledState);
  cube_index = cube.index;
  for (uint32_t f : faces) {
    NameScope scope(g, fmt::format("face{}", f));
    auto target = g.create_image("target", kFace);
    auto draw = g.add_pass("draw", QueueType::Graphics);
    target = draw.write(target, A::ColorAttachmentWrite);
    auto copy = g.add_pass("copy", QueueType::Transfer);
    copy.read(target, A::TransferSrc);
    cube = copy.write(cube, A::TransferDst, Subresource{0, 1, f, 1});
  }
  auto out = g.import_image("out", kFace, {}, present_final(), true);
  auto shade = g.add_pass("shade", QueueType::Graphics);
  shade.read(cube, A::SampledFragment);
  shade.write(out, A::ColorAttachmentWrite);
  return g.compile();
}

TEST(GraphCubeHistory, OnlyTheRenderedFacesMove) {
  uint32_t cube = 0;
  const CompiledGraph cg = frame({1, 4}, kSampledState, cube);
  EXPECT_EQ(order_names(cg),
            (Names{"face1/draw", "face1/copy", "face4/draw", "face4/copy", "shade"}));
  EXPECT_TRUE(cg.culled.empty());
  // Each copy waits for last frame's sampling of its layer (write after read) and transitions it alone.
  for (uint32_t f : {1u, 4u}) {
    const auto& bars = pass_named(cg, fmt::format("face{}/copy", f)).image_barriers;
    const ImageBarrier want = ib(cube, one(0, f), kFrag, kNoAccess, kXfer, kXferW, kReadL, kXferDstL);
    EXPECT_NE(std::find(bars.begin(), bars.end(), want), bars.end()) << "face " << f;
    for (const auto& b : bars) {
      if (b.image == cube) {
        EXPECT_EQ(b.range, one(0, f));
      }
    }
  }
  // The shading makes the two copies visible; the four faces kept from earlier frames need no barrier.
  Bars to_shade;
  for (const auto& b : pass_named(cg, "shade").image_barriers)
    if (b.image == cube) to_shade.push_back(b);
  EXPECT_EQ(to_shade, (Bars{ib(cube, one(0, 1), kXfer, kXferW, kFrag, kSampled, kXferDstL, kReadL),
                            ib(cube, one(0, 4), kXfer, kXferW, kFrag, kSampled, kXferDstL, kReadL)}));
  // Left sampled, as it started: nothing to do after the frame.
  for (const auto& b : cg.final_image_barriers) EXPECT_NE(b.image, cube);
}

TEST(GraphCubeHistory, FirstFrameWritesEveryFaceFromUndefined) {
  uint32_t cube = 0;
  const CompiledGraph cg = frame({0, 1, 2, 3, 4, 5}, ExternalState{}, cube);
  for (uint32_t f = 0; f < 6; ++f) {
    const auto& bars = pass_named(cg, fmt::format("face{}/copy", f)).image_barriers;
    const ImageBarrier want = ib(cube, one(0, f), kNoStage, kNoAccess, kXfer, kXferW, kUndef, kXferDstL);
    EXPECT_NE(std::find(bars.begin(), bars.end(), want), bars.end()) << "face " << f;
  }
}

TEST(GraphCubeHistory, WithoutFacesNothingButTheShadingIsScheduled) {
  // update "once" after the first frame: the cube is only sampled.
  uint32_t cube = 0;
  const CompiledGraph cg = frame({}, kSampledState, cube);
  EXPECT_EQ(order_names(cg), (Names{"shade"}));
  for (const auto& b : pass_named(cg, "shade").image_barriers) EXPECT_NE(b.image, cube);
}

TEST(GraphCubeHistory, AFaceWrittenWithNoReaderIsReturnedToTheSampledLayout) {
  // The case of a single state for the whole image: one face copied and nothing
  // samples the cube this frame, so its layers end in two layouts. The
  // history's final state puts the written layer back, and only it, so the
  // next frame's single initial state (sampled) is true of all six.
  const auto one_face = [](ExternalState final_state, uint32_t& cube_index) {
    Graph g;
    auto cube = g.import_history("cube", kCube, kSampledState, final_state);
    auto target = g.create_image("target", kFace);
    auto draw = g.add_pass("draw", QueueType::Graphics);
    target = draw.write(target, A::ColorAttachmentWrite);
    auto copy = g.add_pass("copy", QueueType::Transfer);
    copy.read(target, A::TransferSrc);
    cube_index = copy.write(cube, A::TransferDst, Subresource{0, 1, 2, 1}).index;
    return g.compile();
  };
  uint32_t cube = 0;
  const CompiledGraph cg = one_face(kSampledState, cube);
  EXPECT_EQ(order_names(cg), (Names{"draw", "copy"}));  // kept: it writes the history's last version
  EXPECT_EQ(cg.final_image_barriers, (Bars{ib(cube, one(0, 2), kXfer, kXferW, kFrag, kSampled, kXferDstL, kReadL)}));
  // Without a final state the graph reports the mix as UNDEFINED, which must
  // not be fed back: every face would be discarded.
  EXPECT_EQ(one_face({}, cube).images[cube].final_state.layout, kUndef);
}

TEST(GraphNameScope, PrefixesPassesAndCreatedResourcesAndNests) {
  Graph g;
  auto env = g.import_image("env", kFace, kSampledState, kSampledState, false);
  std::string pass_name, image_name;
  {
    NameScope outer(g, "cube_ball");
    NameScope inner(g, "px");
    auto t = g.create_image("target", kFace);
    auto p = g.add_pass("draw", QueueType::Graphics);
    p.read(env, A::SampledFragment);
    p.write(t, A::ColorAttachmentWrite);
    p.side_effect();
    pass_name = g.pass_name(p.index());
    image_name = g.image_name(t.index);
  }
  auto after = g.add_pass("after", QueueType::Graphics);
  after.side_effect();
  EXPECT_EQ(pass_name, "cube_ball/px/draw");
  EXPECT_EQ(image_name, "cube_ball/px/target");
  EXPECT_EQ(g.image_name(env.index), "env");  // imports keep their own names
  EXPECT_EQ(g.pass_name(after.index()), "after");
}

} // namespace
} // namespace snell::graph::test

namespace snell::graph::test {
namespace {

TEST(GraphCubeHistory, AFaceMipChainIsBlittedLevelByLevel) {
  // A face copied into mip 0 of its layer, then each mip blitted from the one
  // above it in the same layer: each blit reads one subresource and writes
  // the next, and the shading samples the whole cube.
  const ImageDesc cube_desc{VK_FORMAT_R32G32B32A32_SFLOAT, 16, 16, 6, 3, VK_SAMPLE_COUNT_1_BIT, true};
  Graph g;
  auto cube = g.import_history("cube", cube_desc, kSampledState, kSampledState);
  auto target = g.create_image("target", kFace);
  auto draw = g.add_pass("draw", QueueType::Graphics);
  target = draw.write(target, A::ColorAttachmentWrite);
  auto copy = g.add_pass("copy", QueueType::Transfer);
  copy.read(target, A::TransferSrc);
  cube = copy.write(cube, A::TransferDst, Subresource{0, 1, 3, 1});
  for (uint32_t m = 1; m < 3; ++m) {
    auto blit = g.add_pass(fmt::format("mip{}", m), QueueType::Transfer);
    blit.read(cube, A::TransferSrc, Subresource{m - 1, 1, 3, 1});
    cube = blit.write(cube, A::TransferDst, Subresource{m, 1, 3, 1});
  }
  auto out = g.import_image("out", kFace, {}, present_final(), true);
  auto shade = g.add_pass("shade", QueueType::Graphics);
  shade.read(cube, A::SampledFragment);
  shade.write(out, A::ColorAttachmentWrite);
  const CompiledGraph cg = g.compile();
  EXPECT_EQ(order_names(cg), (Names{"draw", "copy", "mip1", "mip2", "shade"}));
  const uint32_t c = cube.index;
  // mip1: mip 0 written by the copy becomes a source; mip 1 waits for last frame's sampling.
  const auto& b1 = pass_named(cg, "mip1").image_barriers;
  EXPECT_NE(std::find(b1.begin(), b1.end(), ib(c, one(0, 3), kXfer, kXferW, kXfer, kXferR, kXferDstL, kXferSrcL)), b1.end());
  EXPECT_NE(std::find(b1.begin(), b1.end(), ib(c, one(1, 3), kFrag, kNoAccess, kXfer, kXferW, kReadL, kXferDstL)), b1.end());
  // The shading: mips 0 and 1 from source, mip 2 from destination, all of layer 3; no other layer moves.
  Bars to_shade;
  for (const auto& b : pass_named(cg, "shade").image_barriers)
    if (b.image == c) to_shade.push_back(b);
  uint32_t mips_covered = 0;
  for (const auto& b : to_shade) {
    EXPECT_EQ(b.range.base_layer, 3u);
    EXPECT_EQ(b.range.layer_count, 1u);
    EXPECT_EQ(b.new_layout, kReadL);
    EXPECT_EQ(b.old_layout, b.range.base_mip + b.range.mip_count == 3 ? kXferDstL : kXferSrcL);
    mips_covered += b.range.mip_count;
  }
  EXPECT_EQ(mips_covered, 3u);  // mips 0 and 1 (sources) may share one barrier
}

} // namespace
} // namespace snell::graph::test
