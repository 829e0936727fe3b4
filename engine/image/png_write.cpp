#include "engine/image/png_write.hpp"

#include "engine/core/error.hpp"
#include "engine/image/atomic_write.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

#include <climits>

namespace snell::image {

void write_png_srgb8(const std::filesystem::path& file, uint32_t w, uint32_t h, const std::vector<uint8_t>& rgba8) {
  if (w == 0 || h == 0) bad_input("cannot write PNG '{}': empty image {}x{}", file.string(), w, h);
  if (w > uint32_t(INT_MAX / 4) || h > uint32_t(INT_MAX))
    bad_input("cannot write PNG '{}': image {}x{} too large", file.string(), w, h);
  if (rgba8.size() != size_t(w) * h * 4)
    bad_input("cannot write PNG '{}': {} bytes given, expected {}x{}x4 = {}", file.string(), rgba8.size(), w, h,
              size_t(w) * h * 4);
  write_atomically(file, [&](const std::filesystem::path& tmp) {
    const std::string name = tmp.string();
    if (!stbi_write_png(name.c_str(), int(w), int(h), 4, rgba8.data(), int(w * 4)))
      bad_input("cannot write PNG '{}': stb_image_write failed (directory missing or not writable?)", file.string());
  });
}

} // namespace snell::image
