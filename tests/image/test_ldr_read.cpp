// Object textures through stb_image: a PNG written by png_write reads back
// exactly; a missing file, a file that is not an image, a truncated PNG, a
// header claiming more pixels than the limits and a JPEG Huffman table stb
// would overrun are BadInput naming the file; empty IDAT chunks read as absent.
#include "engine/core/error.hpp"
#include "engine/image/ldr_read.hpp"
#include "engine/image/png_write.hpp"

#include <gtest/gtest.h>
#include <jpeglib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <cstdio>
#include <cstdlib>
#include <iterator>

namespace snell::image {
namespace {
namespace fs = std::filesystem;

class LdrRead : public ::testing::Test {
protected:
  fs::path dir_ = fs::temp_directory_path() / ("snell_ldr_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string message_of(const fs::path& p) {
    try {
      read_ldr_rgba8(p);
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput);
      return e.what();
    }
    ADD_FAILURE() << p << " was read";
    return "";
  }
};

TEST_F(LdrRead, PngRoundTrip) {
  std::vector<uint8_t> rgba(5 * 3 * 4);
  for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = uint8_t(i * 7);
  write_png_srgb8(dir_ / "t.png", 5, 3, rgba);
  const Rgba8Image img = read_ldr_rgba8(dir_ / "t.png");
  EXPECT_EQ(img.width, 5u);
  EXPECT_EQ(img.height, 3u);
  EXPECT_EQ(img.rgba, rgba);
}

// A PNG with empty IDAT chunks (allowed, carrying nothing) reads as the same
// PNG without them: one before the first image data (where Debian's
// stb_image would hand memcpy a null destination; fuzz_gltf's find
// stb-png-empty-idat.glb) and one between two.
TEST_F(LdrRead, EmptyIdatChunksReadAsIfAbsent) {
  std::vector<uint8_t> rgba(7 * 4 * 4);
  for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = uint8_t(i * 13 + 5);
  write_png_srgb8(dir_ / "t.png", 7, 4, rgba);
  std::ifstream in(dir_ / "t.png", std::ios::binary);
  std::vector<uint8_t> png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Find the first IDAT chunk (8-byte signature, then length, type, data, CRC).
  size_t at = 8;
  while (at + 8 <= png.size() && std::string(png.begin() + long(at) + 4, png.begin() + long(at) + 8) != "IDAT")
    at += 12 + (size_t(png[at]) << 24 | size_t(png[at + 1]) << 16 | size_t(png[at + 2]) << 8 | png[at + 3]);
  ASSERT_LT(at + 8, png.size());
  const uint8_t empty[12] = {0, 0, 0, 0, 'I', 'D', 'A', 'T', 0x35, 0xAF, 0x06, 0x1E};  // CRC-32 of "IDAT"
  std::vector<uint8_t> odd(png.begin(), png.begin() + long(at));
  odd.insert(odd.end(), empty, empty + 12);
  odd.insert(odd.end(), png.begin() + long(at), png.end());
  const Rgba8Image img = decode_ldr_rgba8(odd.data(), odd.size(), "odd.png");
  EXPECT_EQ(img.width, 7u);
  EXPECT_EQ(img.rgba, rgba);
  // A truncated chunk length still fails cleanly, naming the image.
  std::vector<uint8_t> cut(odd.begin(), odd.begin() + long(at) + 6);
  EXPECT_THROW(decode_ldr_rgba8(cut.data(), cut.size(), "cut.png"), Error);
}

// A JPEG written by libjpeg here (a flat colour) decodes to that colour.
TEST_F(LdrRead, JpegDecodes) {
  jpeg_compress_struct c{};
  jpeg_error_mgr err{};
  c.err = jpeg_std_error(&err);
  jpeg_create_compress(&c);
  unsigned char* out = nullptr;
  unsigned long out_size = 0;
  jpeg_mem_dest(&c, &out, &out_size);
  c.image_width = 16, c.image_height = 8, c.input_components = 3, c.in_color_space = JCS_RGB;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, 95, TRUE);
  jpeg_start_compress(&c, TRUE);
  std::vector<uint8_t> row(16 * 3);
  for (int x = 0; x < 16; ++x) row[x * 3] = 200, row[x * 3 + 1] = 100, row[x * 3 + 2] = 30;
  while (c.next_scanline < c.image_height) {
    JSAMPROW r = row.data();
    jpeg_write_scanlines(&c, &r, 1);
  }
  jpeg_finish_compress(&c);
  jpeg_destroy_compress(&c);
  std::ofstream(dir_ / "flat.jpg", std::ios::binary).write(reinterpret_cast<const char*>(out), std::streamsize(out_size));
  free(out);
  const Rgba8Image img = read_ldr_rgba8(dir_ / "flat.jpg");
  ASSERT_EQ(img.width, 16u);
  ASSERT_EQ(img.height, 8u);
  for (size_t p = 0; p < 16 * 8; ++p) {
    EXPECT_NEAR(img.rgba[p * 4], 200, 3);
    EXPECT_NEAR(img.rgba[p * 4 + 1], 100, 3);
    EXPECT_NEAR(img.rgba[p * 4 + 2], 30, 3);
    EXPECT_EQ(img.rgba[p * 4 + 3], 255);
  }
}

TEST_F(LdrRead, BadFilesNameTheFile) {
  EXPECT_NE(message_of(dir_ / "missing.png").find("missing.png: texture file not found"), std::string::npos);
  std::ofstream(dir_ / "text.png") << "not an image at all";
  EXPECT_NE(message_of(dir_ / "text.png").find("text.png: not a readable image"), std::string::npos);
  // A real PNG cut short after its header.
  std::vector<uint8_t> rgba(64 * 64 * 4, 200);
  write_png_srgb8(dir_ / "whole.png", 64, 64, rgba);
  std::ifstream in(dir_ / "whole.png", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(dir_ / "cut.png", std::ios::binary) << bytes.substr(0, 60);
  EXPECT_NE(message_of(dir_ / "cut.png").find("cut.png"), std::string::npos);
  // A header claiming 100000 x 100000 pixels: refused before decoding.
  std::string huge = bytes;
  const uint8_t side[4] = {0x00, 0x01, 0x86, 0xA0};  // 100000, big-endian, in IHDR
  for (int i = 0; i < 4; ++i) huge[16 + i] = char(side[i]), huge[20 + i] = char(side[i]);
  std::ofstream(dir_ / "huge.png", std::ios::binary) << huge;
  const std::string m = message_of(dir_ / "huge.png");
  EXPECT_NE(m.find("huge.png"), std::string::npos) << m;
  // A JPEG whose Huffman table declares 16 x 19 = 304 codes: Debian's stb_image
  // wrote past its 257-entry table (tests/fuzz/regressions/gltf/); libjpeg refuses it.
  std::string jpeg = "\xFF\xD8\xFF\xC4";
  jpeg += std::string("\x00\x13\x00", 3) + std::string(16, '\x13');
  std::ofstream(dir_ / "dht.jpg", std::ios::binary) << jpeg;
  const std::string d = message_of(dir_ / "dht.jpg");
  EXPECT_NE(d.find("dht.jpg: broken JPEG ("), std::string::npos) << d;
}

} // namespace
} // namespace snell::image
