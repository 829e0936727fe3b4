#pragma once
// Helpers for the scene tests: temp dirs, files, and error-message checks.
#include <atomic>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "engine/core/error.hpp"

namespace snell::scene::test {

class TempDir {
public:
  TempDir() {
    static std::atomic<int> n{0};
    path_ = std::filesystem::temp_directory_path() /
            ("snell_scene_test_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    auto p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

private:
  std::filesystem::path path_;
};

// Runs f, expects a snell::Error of kind BadInput, returns its message ("" + failure otherwise).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const snell::Error& e) {
    EXPECT_EQ(e.kind(), snell::ErrorKind::BadInput) << e.what();
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected snell::Error, got std::exception: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "expected an error, none was thrown";
  return "";
}

// The nested object {"a": {"b": v}} for the path "a.b".
inline nlohmann::json nest(const std::string& path, const nlohmann::json& v) {
  const size_t dot = path.find('.');
  if (dot == std::string::npos) return nlohmann::json{{path, v}};
  return nlohmann::json{{path.substr(0, dot), nest(path.substr(dot + 1), v)}};
}

inline void expect_contains(const std::string& msg, std::initializer_list<std::string> parts) {
  for (const std::string& p : parts)
    EXPECT_NE(msg.find(p), std::string::npos) << "message: " << msg << "\nmissing: " << p;
}

// Sets (or restores) an environment variable for the lifetime of the object.
class EnvVar {
public:
  EnvVar(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) had_ = true, old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~EnvVar() {
    if (had_) ::setenv(name_, old_.c_str(), 1);
    else ::unsetenv(name_);
  }

private:
  const char* name_;
  bool had_ = false;
  std::string old_;
};

} // namespace snell::scene::test
