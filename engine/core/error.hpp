#pragma once
// snell::Error: the one exception type that crosses module boundaries.
// Each module throws it with context (file, field, value, pass, resource)
// already in the message; apps map it to exit code 2 (bad input) or 1.
#include <fmt/format.h>
#include <stdexcept>
#include <string>
#include <utility>

namespace snell {

enum class ErrorKind {
  BadInput,   // a user's file, field, flag or value is wrong: exit code 2
  Unsupported,// the device lacks a feature or limit the request needs: exit code 2
  Internal,   // a bug or a Vulkan failure: exit code 1
};

class Error : public std::runtime_error {
public:
  Error(ErrorKind kind, std::string message)
      : std::runtime_error(std::move(message)), kind_(kind) {}
  ErrorKind kind() const noexcept { return kind_; }
  int exit_code() const noexcept { return kind_ == ErrorKind::Internal ? 1 : 2; }

private:
  ErrorKind kind_;
};

template <typename... Args>
[[noreturn]] void fail(ErrorKind kind, fmt::format_string<Args...> f, Args&&... args) {
  throw Error(kind, fmt::format(f, std::forward<Args>(args)...));
}

template <typename... Args>
[[noreturn]] void bad_input(fmt::format_string<Args...> f, Args&&... args) {
  throw Error(ErrorKind::BadInput, fmt::format(f, std::forward<Args>(args)...));
}

} // namespace snell
