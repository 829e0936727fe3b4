#pragma once
// Environments for the renderer tests: EXR lat-long maps in a temporary
// folder removed with the object, of a function of direction or a constant.
#include "engine/image/exr_write.hpp"

#include <glm/vec3.hpp>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

namespace snell::test {

// An environment given as a function of direction: an EXR lat-long map of
// w x 2w texels, each the function at its centre (OpenEXR's lat-long
// convention, engine/image/envmap_dirs.hpp), in a temporary folder.
class FunctionEnv {
public:
  FunctionEnv(const std::string& tag, const std::function<glm::dvec3(const glm::dvec3&)>& radiance, uint32_t h = 256)
      : dir_(std::filesystem::temp_directory_path() / ("snell_" + tag + "_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(dir_);
    const uint32_t w = 2 * h;
    image::FloatImage env(w, h, 4);
    for (uint32_t y = 0; y < h; ++y)
      for (uint32_t x = 0; x < w; ++x) {
        const double lon = (0.5 - double(x) / (w - 1)) * 2.0 * M_PI, lat = (0.5 - double(y) / (h - 1)) * M_PI;
        const glm::dvec3 d(std::sin(lon) * std::cos(lat), std::sin(lat), std::cos(lon) * std::cos(lat));
        const glm::dvec3 l = radiance(d);
        for (int c = 0; c < 3; ++c) env.at(x, y, c) = float(l[c]);
        env.at(x, y, 3) = 1.0f;
      }
    path_ = (dir_ / "function.exr").string();
    image::write_exr_rgba(path_, env);
  }
  ~FunctionEnv() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  FunctionEnv(const FunctionEnv&) = delete;
  FunctionEnv& operator=(const FunctionEnv&) = delete;
  const std::string& path() const { return path_; }

private:
  std::filesystem::path dir_;
  std::string path_;
};

// A constant environment L: the function map of a 64 x 32 lat-long.
class ConstantEnv : public FunctionEnv {
public:
  ConstantEnv(const std::string& tag, const glm::dvec3& radiance)
      : FunctionEnv(tag, [radiance](const glm::dvec3&) { return radiance; }, 32) {}
};

} // namespace snell::test
