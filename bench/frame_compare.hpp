#pragma once
// snell-bench-frame --compare OLD.json: which rows got slower. Rows are matched
// by (scene, width, height, pass) and compared by floor_ratio, the figure that
// holds across machines; a row is a regression when new > old * (1 + threshold).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace snell::bench {

struct Regression {
  std::string key;  // "scene WxH pass"
  double old_ratio, new_ratio;
};

std::vector<Regression> find_regressions(const nlohmann::json& old_rows, const nlohmann::json& new_rows,
                                         double threshold);

} // namespace snell::bench
