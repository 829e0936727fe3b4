#pragma once
// guarded_main: the one place a program's main() turns exceptions into exit
// codes: snell::Error -> its exit_code() (2 bad input / unsupported, 1
// internal), any other exception -> 1, each printed as "<program>: ...".
#include "engine/core/error.hpp"

#include <exception>
#include <fmt/format.h>

namespace snell {

template <typename Run>
int guarded_main(const char* program, Run&& run) {
  try {
    return run();
  } catch (const Error& e) {
    fmt::print(stderr, "{}: error: {}\n", program, e.what());
    return e.exit_code();
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}: internal error: {}\n", program, e.what());
    return 1;
  }
}

} // namespace snell
