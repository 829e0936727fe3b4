#include "apps/snell/report/report_output.hpp"
#include "apps/snell/report/report_pareto.hpp"
#include "engine/core/error.hpp"
#include "engine/image/atomic_write.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

namespace snell::app::report {
namespace {

std::vector<Row> rows_of(const Report& r, const std::string& family) {
  std::vector<Row> out;
  for (const Row& row : r.rows)
    if (row.family == family) out.push_back(row);
  return out;
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? '\'' : c;
  return q + "\"";
}

// Text inside a gnuplot single-quoted string ('' is a quote).
std::string gp_text(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out;
}

// Only rows with a positive cost (or parameter) and error can sit on log
// axes (the reference itself has error 0).
double x_of(const Row& r) { return r.x_label.empty() ? r.ms : r.x; }
bool plottable(const Row& r) { return x_of(r) > 0 && r.error > 0 && std::isfinite(r.error); }

} // namespace

nlohmann::json to_json(const Report& r) {
  nlohmann::json j;
  j["device"] = r.device;
  j["quick"] = r.quick;
  j["families"] = nlohmann::json::array();
  for (const Family* f : r.families) j["families"].push_back({{"name", f->name}, {"summary", f->summary}});
  j["skipped"] = nlohmann::json::array();
  for (const auto& [family, why] : r.skipped) j["skipped"].push_back({{"family", family}, {"reason", why}});
  j["rows"] = nlohmann::json::array();
  for (const Row& row : r.rows) {
    j["rows"].push_back({{"family", row.family},
                         {"setting", row.setting},
                         {"error", row.error},
                         {"error_metric", row.error_metric},
                         {"reference", row.reference},
                         {"ms", row.ms},
                         {"timing", row.timing},
                         {"default", row.is_default},
                         {"pareto", row.pareto},
                         {"extra", row.extra}});
    if (!row.x_label.empty()) j["rows"].back()["x"] = nlohmann::json{{"value", row.x}, {"label", row.x_label}};
  }
  return j;
}

std::string to_markdown(const Report& r) {
  std::string md = fmt::format("# snell report\n\nDevice: {}{}. Each family's error against its cost, measured "
                               "in this run; * marks the Pareto front, (default) the setting a scene gets "
                               "unless it asks otherwise.\n",
                               r.device, r.quick ? " (--quick: the subset CI runs)" : "");
  for (const Family* f : r.families) {
    const auto rows = rows_of(r, f->name);
    md += fmt::format("\n## {}\n\n{}\n\n", f->name, f->summary);
    if (rows.empty()) {
      md += "No rows (skipped; see stderr).\n";
      continue;
    }
    md += fmt::format("Error: {}. Reference: {}. Time: {}.\n\n", rows.front().error_metric, rows.front().reference,
                      rows.front().timing);
    md += "| setting | error | ms | front | other |\n|---|---|---|---|---|\n";
    for (const Row& row : rows)
      md += fmt::format("| {}{} | {:.4g} | {:.4g} | {} | {} |\n", row.setting, row.is_default ? " (default)" : "",
                        row.error, row.ms, row.pareto ? "*" : "", row.extra.empty() ? "" : row.extra.dump());
    md += fmt::format("\n![{}]({}.png)\n\nThe plot leaves out rows with error 0 (the references themselves) or no "
                      "time; its line is the front of the rows it draws.\n", f->name, f->name);
  }
  return md;
}

namespace {

// Draws stem.png from stem.gp.
void run_gnuplot(const std::string& stem) {
  const std::string cmd = fmt::format("gnuplot '{}.gp' 2>&1", stem);
  if (std::system(cmd.c_str()) != 0)
    fail(ErrorKind::Unsupported, "snell report: gnuplot failed on {}.gp (is gnuplot installed? "
                                 "scripts/setup-deps.sh installs gnuplot-nox)", stem);
}

// A stiff family whose rows name their series: one line per series against
// the parameter, the defaults ringed (stem.dat: one index block per series,
// then the defaults).
std::pair<std::string, std::string> series_plot(const std::string& stem, const Family& f, const std::vector<Row>& rows) {
  std::vector<std::string> names;
  for (const Row& r : rows)
    if (std::find(names.begin(), names.end(), r.series) == names.end()) names.push_back(r.series);
  std::string dat = fmt::format("# {} error setting, one block per series\n", rows.front().x_label);
  std::string plots;
  for (size_t i = 0; i < names.size(); ++i) {
    std::vector<Row> line;
    for (const Row& r : rows)
      if (r.series == names[i]) line.push_back(r);
    std::sort(line.begin(), line.end(), [](const Row& a, const Row& b) { return a.x < b.x; });
    dat += fmt::format("{}# {}\n", i ? "\n\n" : "", names[i]);
    for (const Row& r : line) dat += fmt::format("{:.9g} {:.9g} {}\n", r.x, r.error, quoted(r.setting));
    plots += fmt::format("{}'{}.dat' index {} using 1:2 with linespoints pt 7 ps 0.9 lw 1.5 title '{}'",
                         i ? ", \\\n     " : "", gp_text(stem), i, gp_text(names[i]));
  }
  dat += "\n\n# the defaults\n";
  bool any_default = false;
  for (const Row& r : rows)
    if (r.is_default) dat += fmt::format("{:.9g} {:.9g}\n", r.x, r.error), any_default = true;
  if (any_default)
    plots += fmt::format(", \\\n     '{}.dat' index {} using 1:2 with points pt 6 ps 3 lw 2 lc rgb '#000000' "
                         "title 'default'", gp_text(stem), names.size());
  const std::string gp = fmt::format(
      "# snell report: {0}, error against {3} (drawn by gnuplot from {0}.dat)\n"
      "set terminal pngcairo size 900,600 font ',10'\n"
      "set output '{1}.png'\n"
      "set termoption noenhanced\n"
      "set logscale xy\n"
      "set format xy '%.0e'\n"
      "set grid\n"
      "set key below\n"
      "set title '{0}: {2}'\n"
      "set xlabel '{3}'\n"
      "set ylabel 'error ({4})'\n"
      "plot {5}\n",
      gp_text(f.name), gp_text(stem), gp_text(f.summary), gp_text(rows.front().x_label),
      gp_text(rows.front().error_metric), plots);
  return {dat, gp};
}


// A family every row of which has error 0 (phase-time: the same picture):
// its rows on a linear error axis, which a log axis cannot hold.
void zero_plot(const std::string& stem, const Family& f, const std::vector<Row>& rows) {
  std::string dat = "# x error setting\n";
  bool log_x = true;
  for (const Row& r : rows) {
    dat += fmt::format("{:.9g} {:.9g} {}\n", x_of(r), r.error, quoted(r.setting));
    log_x = log_x && x_of(r) > 0;
  }
  image::write_text_atomically(stem + ".dat", dat);
  const std::string label = rows.front().x_label.empty() ? "ms (" + rows.front().timing + ")" : rows.front().x_label;
  image::write_text_atomically(
      stem + ".gp",
      fmt::format("# snell report: {0} (drawn by gnuplot from {0}.dat)\n"
                  "set terminal pngcairo size 900,600 font ',10'\n"
                  "set termoption noenhanced\n"
                  "set output '{1}.png'\n"
                  "{2}"
                  "set yrange [-1:1]\n"
                  "set grid\n"
                  "set title '{0}: {3}' . \"\\n\" . 'every error is 0, so the axis is linear'\n"
                  "set xlabel '{4}'\n"
                  "set ylabel 'error ({5})'\n"
                  "plot '{1}.dat' using 1:2 with points pt 7 ps 1.2 lc rgb '#3060a0' title 'settings', \\\n"
                  "     '' using 1:2:3 with labels offset char 0.8,0.6 left font ',8' notitle\n",
                  gp_text(f.name), gp_text(stem), log_x ? "set logscale x\n" : "", gp_text(f.summary), gp_text(label),
                  gp_text(rows.front().error_metric)));
  run_gnuplot(stem);
}

} // namespace

void plot_family(const std::filesystem::path& dir, const Family& f, const std::vector<Row>& all) {
  std::vector<Row> rows;
  for (const Row& r : all)
    if (plottable(r)) rows.push_back(r);
  const auto stem = dir / f.name;
  if (rows.empty()) {
    const bool all_zero = !all.empty() && std::all_of(all.begin(), all.end(), [](const Row& r) { return r.error == 0; });
    if (all_zero) zero_plot(stem.string(), f, all);
    return;
  }
  if (!rows.front().x_label.empty() && !rows.front().series.empty()) {
    const auto [dat, gp] = series_plot(stem.string(), f, rows);
    image::write_text_atomically(stem.string() + ".dat", dat);
    image::write_text_atomically(stem.string() + ".gp", gp);
    run_gnuplot(stem.string());
    return;
  }
  // A stiff case plots its error against the parameter pushed to the
  // extreme; a front against cost means nothing there.
  const bool stiff = !rows.front().x_label.empty();
  std::string dat = fmt::format("# {} error setting default pareto\n", stiff ? rows.front().x_label : "ms");
  for (const Row& r : rows)
    dat += fmt::format("{:.9g} {:.9g} {} {} {}\n", x_of(r), r.error, quoted(r.setting), r.is_default ? 1 : 0,
                       r.pareto ? 1 : 0);
  // The front among the rows drawn: a reference with error 0 (off the log
  // axis) would otherwise hide it.
  std::vector<Row> front = stiff ? std::vector<Row>{} : rows;
  mark_pareto(front);
  front.erase(std::remove_if(front.begin(), front.end(), [](const Row& r) { return !r.pareto; }), front.end());
  std::sort(front.begin(), front.end(), [](const Row& a, const Row& b) { return a.ms < b.ms; });
  dat += "\n\n# the Pareto front, cheapest first\n";
  for (const Row& r : front) dat += fmt::format("{:.9g} {:.9g}\n", r.ms, r.error);
  image::write_text_atomically(stem.string() + ".dat", dat);
  const std::string gp = fmt::format(
      "# snell report: {0}, error against time (drawn by gnuplot from {0}.dat)\n"
      "set terminal pngcairo size 900,600 font ',10'\n"
      "set output '{1}.png'\n"
      "set logscale xy\n"
      "set grid\n"
      "set key top right\n"
      "set title '{0}: {2}'\n"
      "set xlabel '{3}'\n"
      "set ylabel 'error ({4})'\n"
      "plot '{1}.dat' index 0 using 1:2 with points pt 7 ps 1.2 lc rgb '#3060a0' title 'settings', \\\n"
      "{5}"
      "     '' index 0 using 1:($4 > 0 ? $2 : 1/0) with points pt 6 ps 3 lw 2 lc rgb '#000000' title 'default', \\\n"
      "     '' index 0 using 1:2:3 with labels offset char 0.8,0.6 left font ',8' notitle\n",
      gp_text(f.name), gp_text(stem.string()), gp_text(f.summary),
      gp_text(stiff ? rows.front().x_label : "ms (" + rows.front().timing + ")"), gp_text(rows.front().error_metric),
      front.empty() ? "" : "     '' index 1 using 1:2 with lines lw 2 lc rgb '#d04020' title 'Pareto front', \\\n");
  image::write_text_atomically(stem.string() + ".gp", gp);
  run_gnuplot(stem.string());
}

} // namespace snell::app::report
