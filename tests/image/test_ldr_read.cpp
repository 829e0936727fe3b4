// Object textures through stb_image: a PNG written by png_write reads back
// exactly; a missing file, a file that is not an image, a truncated PNG and
// a header claiming more pixels than the limits are BadInput naming the file.
#include "engine/core/error.hpp"
#include "engine/image/ldr_read.hpp"
#include "engine/image/png_write.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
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
}

} // namespace
} // namespace snell::image
