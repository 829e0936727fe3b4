#pragma once
// Helpers for the snell_image tests: shared-assets lookup and temp dirs.
#include "tests/support/assets_required.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

namespace snell::image::test {

// SNELL_ASSETS_DIR from the environment, else the CMake cache value.
inline std::filesystem::path assets_dir() {
  if (const char* e = std::getenv("SNELL_ASSETS_DIR"); e && *e) return e;
  return SNELL_ASSETS_DIR_DEFAULT;
}

// A fresh, empty directory under the system temp dir, removed on destruction.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::random_device rd;
    path = std::filesystem::temp_directory_path() /
           ("snell_image_test_" + std::to_string(rd()) + "_" + std::to_string(rd()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

} // namespace snell::image::test


