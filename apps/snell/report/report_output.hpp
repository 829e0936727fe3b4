#pragma once
// What snell report writes into its directory: report.json (every row),
// report.md (a table per family and its plot) and <family>.png, drawn by
// gnuplot (Debian's gnuplot-nox, scripts/setup-deps.sh) from the
// <family>.dat and <family>.gp it writes beside them.
#include "apps/snell/report/report.hpp"

#include <filesystem>

namespace snell::app::report {

struct Report {
  std::string device;
  bool quick = false;
  std::vector<const Family*> families;
  std::vector<Row> rows;
  std::vector<std::pair<std::string, std::string>> skipped;  // family, why
};

nlohmann::json to_json(const Report& r);
std::string to_markdown(const Report& r);
// Writes <family>.dat and .gp and runs gnuplot on them; snell::Error
// (Unsupported) when gnuplot is missing or fails, naming the script.
void plot_family(const std::filesystem::path& dir, const Family& f, const std::vector<Row>& rows);

} // namespace snell::app::report
