// libFuzzer harness: the EXR environment loader (header check, then read,
// under snell's ExrLimits). Each input is an EXR file's bytes, given to the
// loader by path through a memfd (no disk I/O). Every input must either load
// or throw snell::Error naming the file; anything else is a bug.
#include "engine/core/error.hpp"
#include "engine/image/exr_read.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

int memfd() {
  static const int fd = memfd_create("fuzz.exr", 0);
  return fd;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const int fd = memfd();
  if (fd < 0) std::abort();
  if (ftruncate(fd, 0) != 0 || pwrite(fd, data, size, 0) != ssize_t(size)) std::abort();
  const std::string path = "/proc/self/fd/" + std::to_string(fd);
  try {
    snell::image::read_envmap(path);
  } catch (const snell::Error& e) {
    if (std::string(e.what()).find(path) == std::string::npos) {
      std::fprintf(stderr, "error does not name the file: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}
