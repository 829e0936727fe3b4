#include "engine/image/exr_write.hpp"

#include "engine/core/error.hpp"
#include "engine/image/atomic_write.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include <set>

namespace snell::image {
namespace {

struct ChannelSpec {
  std::string name;
  const float* base;
  size_t x_stride, y_stride; // bytes
};

void write_exr(const std::filesystem::path& file, uint32_t w, uint32_t h, const std::vector<ChannelSpec>& chans) {
  if (w == 0 || h == 0) bad_input("cannot write EXR '{}': empty image {}x{}", file.string(), w, h);
  if (w > uint32_t(INT32_MAX) || h > uint32_t(INT32_MAX))
    bad_input("cannot write EXR '{}': image {}x{} too large", file.string(), w, h);
  if (chans.empty()) bad_input("cannot write EXR '{}': no channels", file.string());
  std::set<std::string> seen;
  for (const auto& c : chans) {
    if (c.name.empty()) bad_input("cannot write EXR '{}': empty channel name", file.string());
    if (!c.base) bad_input("cannot write EXR '{}': channel '{}' has no data", file.string(), c.name);
    if (!seen.insert(c.name).second) bad_input("cannot write EXR '{}': duplicate channel '{}'", file.string(), c.name);
  }
  write_atomically(file, [&](const std::filesystem::path& tmp) {
    try {
      Imf::Header header(static_cast<int>(w), static_cast<int>(h));
      header.compression() = Imf::ZIP_COMPRESSION;
      Imf::FrameBuffer fb;
      for (const auto& c : chans) {
        header.channels().insert(c.name, Imf::Channel(Imf::FLOAT));
        fb.insert(c.name, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(c.base)), c.x_stride,
                                     c.y_stride));
      }
      const std::string tmp_name = tmp.string();
      Imf::OutputFile out(tmp_name.c_str(), header);
      out.setFrameBuffer(fb);
      out.writePixels(int(h));
    } catch (const std::exception& e) {
      bad_input("cannot write EXR '{}': {}", file.string(), e.what());
    }
  });
}

} // namespace

void write_exr_rgba(const std::filesystem::path& file, const FloatImage& image) {
  if (image.channels != 4 && image.channels != 3)
    bad_input("cannot write EXR '{}': image has {} channels, expected 3 or 4", file.string(), image.channels);
  if (image.data.size() != size_t(image.width) * image.height * image.channels)
    bad_input("cannot write EXR '{}': data holds {} floats, expected {}x{}x{}", file.string(), image.data.size(),
              image.width, image.height, image.channels);
  const size_t xs = image.channels * sizeof(float), ys = xs * image.width;
  const float* p = image.data.data();
  std::vector<ChannelSpec> chans{{"R", p + 0, xs, ys}, {"G", p + 1, xs, ys}, {"B", p + 2, xs, ys}};
  if (image.channels == 4) chans.push_back({"A", p + 3, xs, ys});
  write_exr(file, image.width, image.height, chans);
}

void write_exr_channels(const std::filesystem::path& file, uint32_t w, uint32_t h,
                        const std::vector<std::pair<std::string, const float*>>& channels) {
  std::vector<ChannelSpec> chans;
  for (const auto& [name, ptr] : channels) chans.push_back({name, ptr, sizeof(float), sizeof(float) * size_t(w)});
  write_exr(file, w, h, chans);
}

} // namespace snell::image
