#include "bench/frame_compare.hpp"

#include <fmt/format.h>
#include <map>

namespace snell::bench {
namespace {

std::string key_of(const nlohmann::json& r) {
  return fmt::format("{} {}x{} {}", r.at("scene").get<std::string>(), r.at("width").get<int>(),
                     r.at("height").get<int>(), r.at("pass").get<std::string>());
}

} // namespace

std::vector<Regression> find_regressions(const nlohmann::json& old_rows, const nlohmann::json& new_rows,
                                         double threshold) {
  std::map<std::string, double> old;
  for (const auto& r : old_rows) old[key_of(r)] = r.at("floor_ratio").get<double>();
  std::vector<Regression> out;
  for (const auto& r : new_rows) {
    auto it = old.find(key_of(r));
    if (it == old.end()) continue;
    const double now = r.at("floor_ratio").get<double>();
    if (now > it->second * (1.0 + threshold)) out.push_back({key_of(r), it->second, now});
  }
  return out;
}

} // namespace snell::bench
