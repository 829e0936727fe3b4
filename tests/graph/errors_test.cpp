// compile() errors name the pass, the resource, the version and the call site.
#include "graph_test_util.hpp"

namespace snell::graph::test::errors {
namespace {

using A = Access;
#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "missing \"" << (part) << "\" in: " << (text)

const ImageDesc kImg{VK_FORMAT_R16G16B16A16_SFLOAT, 8, 8};

std::string compile_error(const Graph& g) {
  try {
    (void)g.compile();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    return e.what();
  }
  ADD_FAILURE() << "compile() did not throw";
  return {};
}

TEST(GraphErrors, Cycle) {
  Graph g;
  auto x = g.create_image("x_img", kImg);
  auto y = g.create_image("y_img", kImg);
  auto pa = g.add_pass("alpha", QueueType::Graphics);
  auto pb = g.add_pass("beta", QueueType::Graphics);
  x = pa.write(x, A::ColorAttachmentWrite);
  y = pb.write(y, A::ColorAttachmentWrite);
  pb.read(x, A::SampledFragment);
  pa.read(y, A::SampledFragment);  // alpha needs beta's y, beta needs alpha's x
  pa.side_effect();
  const std::string msg = compile_error(g);
  EXPECT_CONTAINS(msg, "cycle");
  EXPECT_CONTAINS(msg, "'alpha'");
  EXPECT_CONTAINS(msg, "'beta'");
  EXPECT_CONTAINS(msg, "'x_img'");
  EXPECT_CONTAINS(msg, "'y_img'");
  EXPECT_CONTAINS(msg, "errors_test.cpp");
}

TEST(GraphErrors, ReadOfUnwrittenVersion) {
  Graph g;
  auto gbuf = g.create_image("gbuffer", kImg);
  auto out = g.import_image("out", kImg, {}, {}, true);
  auto light = g.add_pass("lighting", QueueType::Graphics);
  light.read(gbuf, A::SampledFragment);
  light.write(out, A::ColorAttachmentWrite);
  const std::string msg = compile_error(g);
  EXPECT_CONTAINS(msg, "'lighting'");
  EXPECT_CONTAINS(msg, "'gbuffer' version 0");
  EXPECT_CONTAINS(msg, "errors_test.cpp");
}

TEST(GraphErrors, ReadOfUnwrittenFace) {
  Graph g;
  auto env = g.create_image("env", ImageDesc{kImg.format, 8, 8, 6, 1, VK_SAMPLE_COUNT_1_BIT, true});
  env = g.add_pass("face0", QueueType::Graphics).write(env, A::ColorAttachmentWrite, one(0, 0));
  g.add_pass("sample", QueueType::Graphics).side_effect().read(env, A::SampledFragment);
  const std::string msg = compile_error(g);
  EXPECT_CONTAINS(msg, "'sample'");
  EXPECT_CONTAINS(msg, "'env' version 1 (mip 0, layer 1)");
}

TEST(GraphErrors, BlendIntoUnwrittenImage) {
  Graph g;
  auto c = g.create_image("accum", kImg);
  g.add_pass("blend", QueueType::Graphics).side_effect().write(c, A::ColorAttachmentReadWrite);
  const std::string msg = compile_error(g);
  EXPECT_CONTAINS(msg, "'blend' (declared at");
  EXPECT_CONTAINS(msg, "loads image 'accum' version 0");
}

TEST(GraphErrors, ConflictingAccessesInOnePass) {
  {
    Graph g;
    auto img = g.create_image("feedback_img", kImg);
    img = g.add_pass("init", QueueType::Graphics).write(img, A::ColorAttachmentWrite);
    auto p = g.add_pass("loop", QueueType::Graphics);
    p.read(img, A::SampledFragment);
    p.write(img, A::ColorAttachmentWrite);
    p.side_effect();
    const std::string msg = compile_error(g);
    EXPECT_CONTAINS(msg, "'loop'");
    EXPECT_CONTAINS(msg, "'feedback_img'");
    EXPECT_CONTAINS(msg, "SampledFragment");
    EXPECT_CONTAINS(msg, "ColorAttachmentWrite");
  }
  {
    Graph g;
    auto img = g.create_image("twice", kImg);
    auto p = g.add_pass("double", QueueType::Compute);
    img = p.write(img, A::StorageImageWriteCompute);
    p.write(img, A::StorageImageWriteCompute);
    p.side_effect();
    const std::string msg = compile_error(g);
    EXPECT_CONTAINS(msg, "'double'");
    EXPECT_CONTAINS(msg, "writes it twice");
    EXPECT_CONTAINS(msg, "'twice'");
  }
  {
    Graph g;  // same image sampled and copied from: two layouts
    auto img = g.create_image("two_layouts", kImg);
    img = g.add_pass("init", QueueType::Graphics).write(img, A::ColorAttachmentWrite);
    auto p = g.add_pass("mixed", QueueType::Graphics).side_effect();
    p.read(img, A::SampledFragment);
    p.read(img, A::TransferSrc);
    const std::string msg = compile_error(g);
    EXPECT_CONTAINS(msg, "'mixed'");
    EXPECT_CONTAINS(msg, "two layouts");
    EXPECT_CONTAINS(msg, "TRANSFER_SRC_OPTIMAL");
  }
}

TEST(GraphErrors, OutOfRangeSubresource) {
  Graph g;
  auto img = g.create_image("small_mips", ImageDesc{kImg.format, 8, 8, 1, 2});
  g.add_pass("too_far", QueueType::Graphics).side_effect().write(img, A::ColorAttachmentWrite, Subresource{1, 2, 0, 1});
  const std::string msg = compile_error(g);
  EXPECT_CONTAINS(msg, "'too_far'");
  EXPECT_CONTAINS(msg, "'small_mips'");
  EXPECT_CONTAINS(msg, "mips past the end");

  Graph h;
  auto img2 = h.create_image("layered", kImg);
  h.add_pass("bad_layer", QueueType::Graphics).side_effect().write(img2, A::ColorAttachmentWrite, one(0, 1));
  EXPECT_CONTAINS(compile_error(h), "base_layer out of range");
}

TEST(GraphErrors, BadDescs) {
  Graph g;
  g.create_image("bad_cube", ImageDesc{kImg.format, 8, 8, 4, 1, VK_SAMPLE_COUNT_1_BIT, true});
  EXPECT_CONTAINS(compile_error(g), "'bad_cube' is a cube but layers = 4");
  Graph h;
  h.create_image("too_many_mips", ImageDesc{kImg.format, 8, 8, 1, 5});  // 8x8 has 4
  EXPECT_CONTAINS(compile_error(h), "'too_many_mips' has mips = 5");
}

TEST(GraphErrors, StaleWriteAndWrongAccessKinds) {
  {
    Graph g;
    auto v0 = g.create_image("branch", kImg);
    g.add_pass("first", QueueType::Graphics).side_effect().write(v0, A::ColorAttachmentWrite);
    g.add_pass("second", QueueType::Graphics).side_effect().write(v0, A::ColorAttachmentWrite);
    const std::string msg = compile_error(g);
    EXPECT_CONTAINS(msg, "'second' writes image 'branch' version 0");
    EXPECT_CONTAINS(msg, "pass 'first'");
  }
  {
    Graph g;
    auto img = g.create_image("img", kImg);
    g.add_pass("w", QueueType::Graphics).side_effect().write(img, A::SampledFragment);
    EXPECT_CONTAINS(compile_error(g), "read-only access SampledFragment");
  }
  {
    Graph g;
    auto buf = g.create_buffer("buf", BufferDesc{64});
    g.add_pass("w", QueueType::Compute).side_effect().write(buf, A::ColorAttachmentWrite);
    EXPECT_CONTAINS(compile_error(g), "image-only access ColorAttachmentWrite");
  }
  {
    Graph g;
    g.add_pass("ghost", QueueType::Graphics).side_effect().read(ImageHandle{}, A::SampledFragment);
    EXPECT_CONTAINS(compile_error(g), "'ghost' reads an invalid image handle");
  }
}

TEST(GraphErrors, AccessUnsupportedByQueue) {
  Graph g;
  auto img = g.create_image("target_img", kImg);
  g.add_pass("compute_draw", QueueType::Compute).side_effect().write(img, A::ColorAttachmentWrite);
  const std::string msg = compile_error(g);
  EXPECT_CONTAINS(msg, "'compute_draw'");
  EXPECT_CONTAINS(msg, "Compute queue");
  EXPECT_CONTAINS(msg, "'target_img'");
}

} // namespace
} // namespace snell::graph::test::errors
