// EXR write -> read round trips and error reporting of the EXR reader/writers.
#include "engine/core/error.hpp"
#include "engine/image/exr_read.hpp"
#include "engine/image/exr_write.hpp"
#include "engine/image/png_write.hpp"
#include "test_assets.hpp"

#include <ImfEnvmapAttribute.h>
#include <ImfInputFile.h>
#include <ImfStandardAttributes.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

using namespace snell::image;
namespace fs = std::filesystem;

namespace {

// Expects fn() to throw snell::Error of kind BadInput whose message contains every needle.
template <typename Fn>
void expect_bad_input(Fn&& fn, std::initializer_list<std::string> needles) {
  try {
    fn();
    ADD_FAILURE() << "expected snell::Error";
  } catch (const snell::Error& e) {
    EXPECT_EQ(e.kind(), snell::ErrorKind::BadInput);
    for (const auto& n : needles) EXPECT_NE(std::string(e.what()).find(n), std::string::npos) << e.what();
  }
}

FloatImage pattern(uint32_t w, uint32_t h) {
  FloatImage im(w, h, 4);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1e4f, 1e4f);
  for (auto& v : im.data) v = u(rng);
  im.data[0] = std::numeric_limits<float>::denorm_min();
  im.data[1] = std::numeric_limits<float>::max();
  im.data[2] = -0.0f;
  im.data[5] = std::numeric_limits<float>::infinity();
  return im;
}

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Writes a FLOAT scan-line file with the given channels (all value v) and optional envmap attribute.
void write_raw(const fs::path& p, int w, int h, std::vector<std::string> channels, float v, int envmap = -1) {
  Imf::Header hd(w, h);
  if (envmap >= 0) Imf::addEnvmap(hd, Imf::Envmap(envmap));
  std::vector<float> buf(size_t(w) * h, v);
  Imf::FrameBuffer fb;
  for (const auto& c : channels) {
    hd.channels().insert(c, Imf::Channel(Imf::FLOAT));
    fb.insert(c, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(buf.data()), sizeof(float), sizeof(float) * w));
  }
  Imf::OutputFile out(p.string().c_str(), hd);
  out.setFrameBuffer(fb);
  out.writePixels(h);
}

} // namespace

TEST(ExrIo, RgbaRoundTripIsBitExact) {
  test::TempDir tmp;
  const FloatImage im = pattern(37, 19);
  const fs::path p = tmp.path / "rgba.exr";
  write_exr_rgba(p, im);
  EXPECT_FALSE(fs::exists(tmp.path / "rgba.exr.tmp"));
  const FloatImage back = read_exr_rgba(p);
  ASSERT_EQ(back.width, 37u);
  ASSERT_EQ(back.height, 19u);
  ASSERT_EQ(back.channels, 4u);
  ASSERT_EQ(back.data.size(), im.data.size());
  for (size_t i = 0; i < im.data.size(); ++i) ASSERT_TRUE(same_bits(im.data[i], back.data[i])) << "float " << i;
  // Top row first: pixel (3, 0) of the written image is pixel (3, 0) read back.
  EXPECT_EQ(back.at(3, 0, 1), im.at(3, 0, 1));

  // The writer checked by OpenEXR's own reader, not snell's: 32-bit float
  // R, G, B, A channels, bit-exact, top row first.
  Imf::InputFile in(p.string().c_str());
  const auto dw = in.header().dataWindow();
  ASSERT_EQ(dw.max.x - dw.min.x + 1, 37);
  ASSERT_EQ(dw.max.y - dw.min.y + 1, 19);
  std::vector<float> planes[4];
  Imf::FrameBuffer fb;
  const char* names[4] = {"R", "G", "B", "A"};
  for (int c = 0; c < 4; ++c) {
    ASSERT_NE(in.header().channels().findChannel(names[c]), nullptr) << names[c];
    EXPECT_EQ(in.header().channels().findChannel(names[c])->type, Imf::FLOAT) << names[c];
    planes[c].assign(37 * 19, -9.0f);
    fb.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(planes[c].data() - dw.min.x - dw.min.y * 37),
                                   sizeof(float), sizeof(float) * 37));
  }
  in.setFrameBuffer(fb);
  in.readPixels(dw.min.y, dw.max.y);
  for (uint32_t y = 0; y < 19; ++y)
    for (uint32_t x = 0; x < 37; ++x)
      for (int c = 0; c < 4; ++c)
        ASSERT_TRUE(same_bits(planes[c][y * 37 + x], im.at(x, y, uint32_t(c)))) << x << "," << y << " " << names[c];
}

TEST(ExrIo, NamedChannelsRoundTripIsBitExact) {
  test::TempDir tmp;
  const uint32_t w = 16, h = 8;
  std::vector<float> height(w * h), dx(w * h), jac(w * h);
  for (uint32_t i = 0; i < w * h; ++i) {
    height[i] = std::sin(0.37f * float(i));
    dx[i] = -1.0f / float(i + 1);
    jac[i] = 1e-30f * float(i);
  }
  const fs::path p = tmp.path / "chans.exr";
  write_exr_channels(p, w, h, {{"height", height.data()}, {"dx", dx.data()}, {"jacobian", jac.data()}});
  Imf::InputFile in(p.string().c_str());
  const auto dw = in.header().dataWindow();
  ASSERT_EQ(dw.max.x - dw.min.x + 1, int(w));
  ASSERT_EQ(dw.max.y - dw.min.y + 1, int(h));
  std::vector<float> rh(w * h, -9), rdx(w * h, -9), rj(w * h, -9);
  Imf::FrameBuffer fb;
  auto slice = [&](std::vector<float>& v) {
    return Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(v.data()), sizeof(float), sizeof(float) * w);
  };
  ASSERT_NE(in.header().channels().findChannel("height"), nullptr);
  EXPECT_EQ(in.header().channels().findChannel("height")->type, Imf::FLOAT);
  fb.insert("height", slice(rh));
  fb.insert("dx", slice(rdx));
  fb.insert("jacobian", slice(rj));
  in.setFrameBuffer(fb);
  in.readPixels(dw.min.y, dw.max.y);
  for (uint32_t i = 0; i < w * h; ++i) {
    ASSERT_TRUE(same_bits(rh[i], height[i]));
    ASSERT_TRUE(same_bits(rdx[i], dx[i]));
    ASSERT_TRUE(same_bits(rj[i], jac[i]));
  }
}

TEST(ExrIo, MissingChannelsGetDefaultsAndLuminanceIsReplicated) {
  test::TempDir tmp;
  write_raw(tmp.path / "g.exr", 4, 2, {"G"}, 0.25f);
  const FloatImage g = read_exr_rgba(tmp.path / "g.exr");
  EXPECT_EQ(g.at(1, 1, 0), 0.0f);
  EXPECT_EQ(g.at(1, 1, 1), 0.25f);
  EXPECT_EQ(g.at(1, 1, 2), 0.0f);
  EXPECT_EQ(g.at(1, 1, 3), 1.0f);
  write_raw(tmp.path / "y.exr", 4, 2, {"Y"}, 0.75f);
  const FloatImage y = read_exr_rgba(tmp.path / "y.exr");
  for (int c = 0; c < 3; ++c) EXPECT_EQ(y.at(3, 0, c), 0.75f);
  EXPECT_EQ(y.at(3, 0, 3), 1.0f);
  write_raw(tmp.path / "z.exr", 4, 2, {"Z"}, 1.0f);
  expect_bad_input([&] { read_exr_rgba(tmp.path / "z.exr"); }, {"z.exr", "Z"});
}

TEST(ExrIo, EnvmapLayoutFromAttributeOrShape) {
  test::TempDir tmp;
  write_raw(tmp.path / "ll.exr", 8, 4, {"R", "G", "B"}, 1.0f);
  EXPECT_EQ(read_envmap(tmp.path / "ll.exr").layout, EnvMap::Layout::LatLong);
  write_raw(tmp.path / "sq.exr", 8, 8, {"R", "G", "B"}, 1.0f);
  expect_bad_input([&] { read_envmap(tmp.path / "sq.exr"); }, {"sq.exr", "8x8"});
  write_raw(tmp.path / "cube.exr", 4, 24, {"R", "G", "B"}, 1.0f, Imf::ENVMAP_CUBE);
  const EnvMap c = read_envmap(tmp.path / "cube.exr");
  EXPECT_EQ(c.layout, EnvMap::Layout::Cube);
  EXPECT_EQ(c.image.height, 24u);
  write_raw(tmp.path / "badcube.exr", 4, 20, {"R"}, 1.0f, Imf::ENVMAP_CUBE);
  expect_bad_input([&] { read_envmap(tmp.path / "badcube.exr"); }, {"badcube.exr", "4x20"});
  write_raw(tmp.path / "badll.exr", 6, 4, {"R"}, 1.0f, Imf::ENVMAP_LATLONG);
  expect_bad_input([&] { read_envmap(tmp.path / "badll.exr"); }, {"badll.exr", "6x4"});
}

TEST(ExrIo, DataWindowOriginIsDropped) {
  test::TempDir tmp;
  const fs::path p = tmp.path / "offset.exr";
  const int w = 5, h = 3;
  Imf::Header hd(Imath::Box2i(Imath::V2i(-4, -4), Imath::V2i(20, 20)), Imath::Box2i(Imath::V2i(-2, 7), Imath::V2i(-2 + w - 1, 7 + h - 1)));
  hd.channels().insert("R", Imf::Channel(Imf::FLOAT));
  std::vector<float> buf(w * h);
  for (int i = 0; i < w * h; ++i) buf[i] = float(i);
  Imf::FrameBuffer fb;
  fb.insert("R", Imf::Slice::Make(Imf::FLOAT, buf.data(), hd.dataWindow(), sizeof(float), sizeof(float) * w));
  {
    Imf::OutputFile out(p.string().c_str(), hd);
    out.setFrameBuffer(fb);
    out.writePixels(h);
  }
  const FloatImage im = read_exr_rgba(p);
  ASSERT_EQ(im.width, uint32_t(w));
  ASSERT_EQ(im.height, uint32_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) EXPECT_EQ(im.at(x, y, 0), float(y * w + x));
}

TEST(ExrIo, MissingFileErrorNamesTheFile) {
  const fs::path p = fs::temp_directory_path() / "snell_no_such_file_8d1f.exr";
  expect_bad_input([&] { read_exr_rgba(p); }, {p.string(), "does not exist"});
  expect_bad_input([&] { read_envmap(p); }, {p.string()});
}

TEST(ExrIo, NotAnExrAndOverLimits) {
  test::TempDir tmp;
  const fs::path txt = tmp.path / "hello.exr";
  std::ofstream(txt) << "hello, this is not an EXR file";
  expect_bad_input([&] { read_exr_rgba(txt); }, {txt.string(), "not an EXR"});
  write_raw(tmp.path / "big.exr", 64, 32, {"R"}, 1.0f);
  ExrLimits small;
  small.max_pixels = 1000;
  expect_bad_input([&] { read_exr_rgba(tmp.path / "big.exr", small); }, {"big.exr", "64x32"});
  small = {};
  small.max_dim = 40;
  expect_bad_input([&] { read_exr_rgba(tmp.path / "big.exr", small); }, {"big.exr", "64x32"});
  small = {};
  small.max_file_bytes = 100;
  expect_bad_input([&] { read_exr_rgba(tmp.path / "big.exr", small); }, {"big.exr", "bytes"});
}

TEST(ExrIo, TruncatedCopiesOfARealExrGiveErrors) {
  test::TempDir tmp;
  const fs::path full = tmp.path / "full.exr";
  write_exr_rgba(full, pattern(64, 64));
  std::ifstream in(full, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 1000u);
  for (size_t cut : {size_t(4), size_t(40), size_t(300), bytes.size() / 2, bytes.size() - 1}) {
    const fs::path p = tmp.path / ("cut_" + std::to_string(cut) + ".exr");
    std::ofstream(p, std::ios::binary).write(bytes.data(), std::streamsize(cut));
    expect_bad_input([&] { read_exr_rgba(p); }, {p.string()});
  }
}

TEST(ExrIo, FailedWriteLeavesExistingFileUntouched) {
  test::TempDir tmp;
  const fs::path p = tmp.path / "keep.exr";
  write_exr_rgba(p, pattern(8, 8));
  const auto size_before = fs::file_size(p);
  FloatImage bad(8, 8, 4);
  bad.data.resize(10); // inconsistent
  expect_bad_input([&] { write_exr_rgba(p, bad); }, {"keep.exr"});
  EXPECT_EQ(fs::file_size(p), size_before);
  const fs::path nodir = tmp.path / "no" / "such" / "dir" / "x.exr";
  expect_bad_input([&] { write_exr_rgba(nodir, pattern(4, 4)); }, {"x.exr"});
  expect_bad_input([&] { write_png_srgb8(nodir.string() + ".png", 2, 2, std::vector<uint8_t>(16, 9)); }, {"x.exr.png"});
  EXPECT_FALSE(fs::exists(tmp.path / "keep.exr.tmp"));
}

TEST(ExrIo, PngIsWrittenAtomically) {
  test::TempDir tmp;
  const fs::path p = tmp.path / "a.png";
  std::vector<uint8_t> px(3 * 2 * 4, 200);
  write_png_srgb8(p, 3, 2, px);
  std::ifstream in(p, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  EXPECT_FALSE(fs::exists(tmp.path / "a.png.tmp"));
  expect_bad_input([&] { write_png_srgb8(p, 3, 3, px); }, {"a.png"});
}
