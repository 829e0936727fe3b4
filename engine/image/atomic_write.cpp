#include "engine/image/atomic_write.hpp"

#include "engine/core/error.hpp"

#include <fstream>
#include <system_error>

namespace snell::image {
namespace fs = std::filesystem;

void write_atomically(const fs::path& file, const std::function<void(const fs::path& tmp)>& write) {
  fs::path tmp = file;
  tmp += ".tmp";
  std::error_code ec;
  try {
    write(tmp);
  } catch (const snell::Error& e) {
    fs::remove(tmp, ec);
    throw;
  } catch (const std::exception& e) {
    fs::remove(tmp, ec);
    bad_input("cannot write '{}': {}", file.string(), e.what());
  } catch (...) {
    fs::remove(tmp, ec);
    bad_input("cannot write '{}': unknown error", file.string());
  }
  fs::rename(tmp, file, ec);
  if (ec) {
    std::error_code ec2;
    fs::remove(tmp, ec2);
    bad_input("cannot write '{}': renaming '{}' into place failed: {}", file.string(), tmp.string(), ec.message());
  }
}

} // namespace snell::image

namespace snell::image {

void write_text_atomically(const std::filesystem::path& file, const std::string& text) {
  write_atomically(file, [&](const std::filesystem::path& tmp) {
    std::ofstream o(tmp, std::ios::binary);
    o << text;
    o.close();
    if (!o) bad_input("cannot write '{}'", tmp.string());
  });
}

} // namespace snell::image
