#include "engine/image/exr_read.hpp"

#include "engine/core/error.hpp"
#include "engine/image/exr_header_check.hpp"

#include <ImfChannelList.h>
#include <ImfEnvmap.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfThreading.h>

#include <mutex>
#include <new>
#include <optional>

// Robustness: check_exr_header() refuses every file of the shared damaged
// corpus (openexr-images/damaged, 178 files) before decoding, or decoding
// fails with OpenEXR's exception; the slowest takes ~0.2 s / 146 MiB.
// Imf::checkOpenEXRFile(reduceMemory, reduceTime) was measured and NOT kept:
// it adds 0.05-0.25 s per good env map (2-4x the load), flags no extra
// corpus file, and with enableCoreCheck (3.1.5) rejects the valid shared maps.
namespace snell::image {
namespace {

bool has_channel(const ExrHeaderInfo& info, const char* name) {
  for (const auto& c : info.channels)
    if (c.name == name) return true;
  return false;
}

std::string channel_list(const ExrHeaderInfo& info) {
  std::string s;
  for (const auto& c : info.channels) s += (s.empty() ? "" : ", ") + c.name;
  return s;
}

struct Decoded {
  FloatImage image;
  std::optional<int> envmap;
};

Decoded decode_rgba(const std::filesystem::path& file, const ExrLimits& limits) {
  static std::once_flag threads_once;
  std::call_once(threads_once, [] { Imf::setGlobalThreadCount(0); });

  const ExrHeaderInfo info = check_exr_header(file, limits);
  const std::string name = file.string();
  const bool rgb = has_channel(info, "R") || has_channel(info, "G") || has_channel(info, "B");
  const bool luminance = !rgb && has_channel(info, "Y");
  if (!rgb && !luminance)
    bad_input("EXR file '{}' has none of the channels R, G, B, Y (it has: {})", name, channel_list(info));

  Decoded out;
  out.envmap = info.envmap;
  out.image = FloatImage(info.width, info.height, 4, 0.0f);
  try {
    Imf::InputFile in(name.c_str());
    const Imath::Box2i dw = in.header().dataWindow();
    if (dw.min.x != info.min_x || dw.min.y != info.min_y || dw.max.x != info.max_x || dw.max.y != info.max_y)
      bad_input("EXR file '{}' is damaged: inconsistent data window", name);
    float* base = out.image.data.data();
    const size_t xs = 4 * sizeof(float), ys = xs * info.width;
    Imf::FrameBuffer fb;
    if (luminance) {
      fb.insert("Y", Imf::Slice::Make(Imf::FLOAT, base, dw, xs, ys, 1, 1, 0.0));
    } else {
      fb.insert("R", Imf::Slice::Make(Imf::FLOAT, base + 0, dw, xs, ys, 1, 1, 0.0));
      fb.insert("G", Imf::Slice::Make(Imf::FLOAT, base + 1, dw, xs, ys, 1, 1, 0.0));
      fb.insert("B", Imf::Slice::Make(Imf::FLOAT, base + 2, dw, xs, ys, 1, 1, 0.0));
    }
    fb.insert("A", Imf::Slice::Make(Imf::FLOAT, base + 3, dw, xs, ys, 1, 1, 1.0));
    in.setFrameBuffer(fb);
    in.readPixels(dw.min.y, dw.max.y);
  } catch (const snell::Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    bad_input("EXR file '{}' is damaged: out of memory while decoding", name);
  } catch (const std::exception& e) {
    bad_input("EXR file '{}' is damaged: {}", name, e.what());
  } catch (...) {
    bad_input("EXR file '{}' is damaged: unknown exception while decoding", name);
  }
  if (luminance) {
    float* p = out.image.data.data();
    for (size_t i = 0, n = size_t(info.width) * info.height; i < n; ++i, p += 4) p[1] = p[2] = p[0];
  }
  return out;
}

} // namespace

FloatImage read_exr_rgba(const std::filesystem::path& file, ExrLimits limits) {
  return decode_rgba(file, limits).image;
}

EnvMap read_envmap(const std::filesystem::path& file, ExrLimits limits) {
  Decoded d = decode_rgba(file, limits);
  const uint32_t w = d.image.width, h = d.image.height;
  EnvMap env;
  if (!d.envmap) {
    if (uint64_t(w) != 2ull * h)
      bad_input("EXR file '{}' ({}x{}) has no envmap attribute and is not a lat-long map (width != 2 * height)",
                file.string(), w, h);
    env.layout = EnvMap::Layout::LatLong;
  } else if (*d.envmap == Imf::ENVMAP_LATLONG) {
    if (uint64_t(w) != 2ull * h)
      bad_input("EXR file '{}' is a lat-long envmap of {}x{}; width must be 2 * height", file.string(), w, h);
    env.layout = EnvMap::Layout::LatLong;
  } else {
    if (uint64_t(h) != 6ull * w)
      bad_input("EXR file '{}' is a cube envmap of {}x{}; height must be 6 * width", file.string(), w, h);
    env.layout = EnvMap::Layout::Cube;
  }
  env.image = std::move(d.image);
  return env;
}

} // namespace snell::image
