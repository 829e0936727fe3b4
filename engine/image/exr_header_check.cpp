#include "engine/image/exr_header_check.hpp"

#include "engine/core/error.hpp"

#include <openexr.h>

#include <array>
#include <fstream>
#include <system_error>

namespace snell::image {
namespace fs = std::filesystem;

namespace {

thread_local std::string g_core_message; // last message of OpenEXR's core parser

void core_error_handler(exr_const_context_t, exr_result_t code, const char* msg) {
  g_core_message = fmt::format("{} ({})", msg ? msg : "", exr_get_error_code_as_string(code));
}

struct ContextCloser {
  void operator()(exr_context_t* c) const {
    if (*c) exr_finish(c);
    delete c;
  }
};

std::string core_message(exr_result_t rv) {
  if (!g_core_message.empty()) return g_core_message;
  return fmt::format("{} ({})", exr_get_default_error_message(rv), exr_get_error_code_as_string(rv));
}

// Walks the header's attribute table (name\0 type\0 int32 size, value) on
// its own, before OpenEXR reads it: every declared size must fit in what is
// left of the file. OpenEXRCore accepted, and the C++ reader then allocated,
// a string attribute declaring 1.9 GB in a 2.5 KB file (found by fuzzing:
// tests/fuzz/regressions/exr/).
void check_attribute_sizes(std::ifstream& in, const fs::path& file, uint64_t file_bytes, bool long_names) {
  const size_t max_name = long_names ? 255 : 31;
  auto read_cstr = [&](const char* what) {
    std::string s;
    for (char ch; s.size() <= max_name;) {
      if (!in.get(ch)) bad_input("EXR file '{}' is damaged: the header ends inside an attribute {}", file.string(), what);
      if (ch == '\0') return s;
      s.push_back(ch);
    }
    bad_input("EXR file '{}' is damaged: an attribute {} is longer than {} characters", file.string(), what, max_name);
  };
  for (int count = 0;; ++count) {
    if (count > 100000) bad_input("EXR file '{}' is damaged: more than 100000 header attributes", file.string());
    const std::string name = read_cstr("name");
    if (name.empty()) return;  // end of the header
    read_cstr("type");
    unsigned char b[4];
    if (!in.read(reinterpret_cast<char*>(b), 4))
      bad_input("EXR file '{}' is damaged: attribute '{}' has no size", file.string(), name);
    const int32_t size = int32_t(uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24);
    const uint64_t at = uint64_t(in.tellg());
    if (size < 0 || uint64_t(size) > file_bytes - std::min(file_bytes, at))
      bad_input("EXR file '{}' is damaged: attribute '{}' declares {} bytes but only {} remain in the file",
                file.string(), name, size, file_bytes - std::min(file_bytes, at));
    in.seekg(size, std::ios::cur);
  }
}

void check_file_and_magic(const fs::path& file, const ExrLimits& limits, ExrHeaderInfo& info) {
  std::error_code ec;
  const auto st = fs::status(file, ec);
  if (ec || !fs::exists(st)) bad_input("EXR file '{}' does not exist", file.string());
  if (!fs::is_regular_file(st)) bad_input("EXR file '{}' is not a regular file", file.string());
  info.file_bytes = fs::file_size(file, ec);
  if (ec) bad_input("EXR file '{}': cannot read its size: {}", file.string(), ec.message());
  if (info.file_bytes > limits.max_file_bytes)
    bad_input("EXR file '{}' is {} bytes, over the limit of {} bytes", file.string(), info.file_bytes,
              limits.max_file_bytes);
  if (info.file_bytes < 8) bad_input("'{}' is not an EXR file: only {} bytes", file.string(), info.file_bytes);

  std::array<unsigned char, 8> head{};
  std::ifstream in(file, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(head.data()), head.size()))
    bad_input("EXR file '{}' cannot be read", file.string());
  if (head[0] != 0x76 || head[1] != 0x2f || head[2] != 0x31 || head[3] != 0x01)
    bad_input("'{}' is not an EXR file: bad magic number {:02x} {:02x} {:02x} {:02x}", file.string(), head[0],
              head[1], head[2], head[3]);
  if (head[4] != 2) bad_input("EXR file '{}' has unsupported format version {}", file.string(), head[4]);
  const uint32_t flags = uint32_t(head[5]) << 8 | uint32_t(head[6]) << 16 | uint32_t(head[7]) << 24;
  if (flags & 0x800) bad_input("EXR file '{}' holds deep data, which is not supported", file.string());
  if (flags & ~uint32_t(0x200 | 0x400 | 0x1000))
    bad_input("EXR file '{}' is damaged: unknown version flags 0x{:08x}", file.string(), flags);
  check_attribute_sizes(in, file, info.file_bytes, (flags & 0x400) != 0);
}

} // namespace

ExrHeaderInfo check_exr_header(const fs::path& file, const ExrLimits& limits) {
  ExrHeaderInfo info;
  check_file_and_magic(file, limits, info);
  const std::string name = file.string();

  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.error_handler_fn = &core_error_handler;
  // The core parser's own size caps are set above ours (2x) so that ordinary
  // over-limit files get our clearer "over the limit" message below.
  init.max_image_width = int(std::min<uint64_t>(2ull * limits.max_dim, 1u << 30));
  init.max_image_height = init.max_image_width;
  init.max_tile_width = init.max_image_width;
  init.max_tile_height = init.max_image_width;
  g_core_message.clear();

  std::unique_ptr<exr_context_t, ContextCloser> ctx(new exr_context_t(nullptr));
  exr_result_t rv = exr_start_read(ctx.get(), name.c_str(), &init);
  if (rv != EXR_ERR_SUCCESS) bad_input("EXR file '{}' is damaged: header: {}", name, core_message(rv));
  const exr_context_t c = *ctx;

  int parts = 0;
  if ((rv = exr_get_count(c, &parts)) != EXR_ERR_SUCCESS)
    bad_input("EXR file '{}' is damaged: {}", name, core_message(rv));
  if (parts != 1) bad_input("EXR file '{}' has {} parts; only single-part files are supported", name, parts);

  exr_storage_t storage{};
  if ((rv = exr_get_storage(c, 0, &storage)) != EXR_ERR_SUCCESS)
    bad_input("EXR file '{}' is damaged: {}", name, core_message(rv));
  if (storage == EXR_STORAGE_DEEP_SCANLINE || storage == EXR_STORAGE_DEEP_TILED)
    bad_input("EXR file '{}' holds deep data, which is not supported", name);
  if (storage != EXR_STORAGE_SCANLINE && storage != EXR_STORAGE_TILED)
    bad_input("EXR file '{}' has unknown storage type {}", name, int(storage));
  info.tiled = storage == EXR_STORAGE_TILED;

  exr_attr_box2i_t dw{};
  if ((rv = exr_get_data_window(c, 0, &dw)) != EXR_ERR_SUCCESS)
    bad_input("EXR file '{}' is damaged: data window: {}", name, core_message(rv));
  const int64_t w = int64_t(dw.max.x) - int64_t(dw.min.x) + 1;
  const int64_t h = int64_t(dw.max.y) - int64_t(dw.min.y) + 1;
  if (w <= 0 || h <= 0)
    bad_input("EXR file '{}' is damaged: empty or inverted data window ({},{})-({},{})", name, dw.min.x, dw.min.y,
              dw.max.x, dw.max.y);
  if (w > int64_t(limits.max_dim) || h > int64_t(limits.max_dim))
    bad_input("EXR file '{}' is {}x{} pixels, over the limit of {} per side", name, w, h, limits.max_dim);
  if (uint64_t(w) * uint64_t(h) > limits.max_pixels)
    bad_input("EXR file '{}' is {}x{} = {} pixels, over the limit of {}", name, w, h, uint64_t(w) * uint64_t(h),
              limits.max_pixels);
  info.min_x = dw.min.x;
  info.min_y = dw.min.y;
  info.max_x = dw.max.x;
  info.max_y = dw.max.y;
  info.width = uint32_t(w);
  info.height = uint32_t(h);

  if (info.tiled) {
    uint32_t tx = 0, ty = 0;
    exr_tile_level_mode_t level{};
    exr_tile_round_mode_t round{};
    if ((rv = exr_get_tile_descriptor(c, 0, &tx, &ty, &level, &round)) != EXR_ERR_SUCCESS)
      bad_input("EXR file '{}' is damaged: tile description: {}", name, core_message(rv));
    if (tx == 0 || ty == 0 || tx > limits.max_dim || ty > limits.max_dim ||
        uint64_t(tx) * uint64_t(ty) > limits.max_pixels)
      bad_input("EXR file '{}' has a bad tile size {}x{} (limit {} per side)", name, tx, ty, limits.max_dim);
    if (level != EXR_TILE_ONE_LEVEL && level != EXR_TILE_MIPMAP_LEVELS && level != EXR_TILE_RIPMAP_LEVELS)
      bad_input("EXR file '{}' is damaged: unknown tile level mode {}", name, int(level));
    info.tile_x = tx;
    info.tile_y = ty;
  }

  // Every chunk (scan-line block or tile, all levels) has an 8-byte entry in
  // the offset table, so a header that declares more chunks than the file
  // can hold is damaged; refusing it here avoids huge offset-table reads.
  int32_t chunks = 0;
  if ((rv = exr_get_chunk_count(c, 0, &chunks)) != EXR_ERR_SUCCESS)
    bad_input("EXR file '{}' is damaged: chunk count: {}", name, core_message(rv));
  if (chunks <= 0 || uint64_t(chunks) * 8 > info.file_bytes)
    bad_input("EXR file '{}' is damaged: header declares {} chunks but the file has only {} bytes", name, chunks,
              info.file_bytes);

  const exr_attr_chlist_t* chlist = nullptr;
  if ((rv = exr_get_channels(c, 0, &chlist)) != EXR_ERR_SUCCESS || !chlist)
    bad_input("EXR file '{}' is damaged: channel list: {}", name, core_message(rv));
  if (chlist->num_channels <= 0) bad_input("EXR file '{}' has no channels", name);
  if (chlist->num_channels > limits.max_channels)
    bad_input("EXR file '{}' has {} channels, over the limit of {}", name, chlist->num_channels,
              limits.max_channels);
  for (int i = 0; i < chlist->num_channels; ++i) {
    const exr_attr_chlist_entry_t& e = chlist->entries[i];
    std::string ch(e.name.str ? e.name.str : "", e.name.str ? size_t(std::max(0, e.name.length)) : 0);
    if (e.x_sampling != 1 || e.y_sampling != 1)
      bad_input("EXR file '{}': channel '{}' is subsampled ({}x{}); only sampling 1 is supported", name, ch,
                e.x_sampling, e.y_sampling);
    if (e.pixel_type != EXR_PIXEL_UINT && e.pixel_type != EXR_PIXEL_HALF && e.pixel_type != EXR_PIXEL_FLOAT)
      bad_input("EXR file '{}': channel '{}' has unknown pixel type {}", name, ch, int(e.pixel_type));
    info.channels.push_back({std::move(ch), int(e.pixel_type)});
  }

  exr_envmap_t env{};
  rv = exr_attr_get_envmap(c, 0, "envmap", &env);
  if (rv == EXR_ERR_SUCCESS) {
    if (env != EXR_ENVMAP_LATLONG && env != EXR_ENVMAP_CUBE)
      bad_input("EXR file '{}' has an unknown envmap attribute value {}", name, int(env));
    info.envmap = int(env);
  } else if (rv != EXR_ERR_NO_ATTR_BY_NAME) {
    bad_input("EXR file '{}': attribute 'envmap' is unreadable: {}", name, core_message(rv));
  }
  return info;
}

} // namespace snell::image
