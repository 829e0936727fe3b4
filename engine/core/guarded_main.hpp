#pragma once
// guarded_main: the one place a program's main() turns exceptions into exit
// codes: snell::Error -> its exit_code() (2 bad input / unsupported, 1
// internal), any other exception -> 1, each printed as "<program>: ...".
#include "engine/core/error.hpp"

#include <exception>
#include <string_view>
#include <fmt/format.h>

namespace snell {

template <typename Run>
int guarded_main(const char* program, Run&& run) {
  try {
    return run();
  } catch (const Error& e) {
    // A message that already names the program (the parser's do) is not prefixed twice.
    std::string_view what = e.what(), name = program;
    if (what.substr(0, name.size() + 2) == fmt::format("{}: ", name)) what.remove_prefix(name.size() + 2);
    fmt::print(stderr, "{}: error: {}\n", program, what);
    return e.exit_code();
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}: internal error: {}\n", program, e.what());
    return 1;
  }
}

} // namespace snell
