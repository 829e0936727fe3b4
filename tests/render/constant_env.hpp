#pragma once
// A constant environment for the renderer tests: an EXR lat-long map of
// radiance L in every direction, in a temporary folder removed with the object.
#include "engine/image/exr_write.hpp"

#include <glm/vec3.hpp>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace snell::test {

class ConstantEnv {
public:
  ConstantEnv(const std::string& tag, const glm::dvec3& radiance)
      : dir_(std::filesystem::temp_directory_path() / ("snell_" + tag + "_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(dir_);
    image::FloatImage env(64, 32, 4);  // lat-long: width = 2 height
    for (uint32_t y = 0; y < 32; ++y)
      for (uint32_t x = 0; x < 64; ++x) {
        for (int c = 0; c < 3; ++c) env.at(x, y, c) = float(radiance[c]);
        env.at(x, y, 3) = 1.0f;
      }
    path_ = (dir_ / "constant.exr").string();
    image::write_exr_rgba(path_, env);
  }
  ~ConstantEnv() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  ConstantEnv(const ConstantEnv&) = delete;
  ConstantEnv& operator=(const ConstantEnv&) = delete;
  const std::string& path() const { return path_; }

private:
  std::filesystem::path dir_;
  std::string path_;
};

} // namespace snell::test
