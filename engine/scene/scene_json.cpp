// scene_to_json and the generated field tables (--help, README).
#include <algorithm>

#include <fmt/format.h>

#include "engine/scene/scene_detail.hpp"
#include "engine/scene/scene_schema.hpp"

namespace snell::scene {
using json = nlohmann::json;

namespace {
struct Row {
  std::string path, type, def, range, doc;
};

// Defaults as shown in the tables: doubles to 6 significant digits.
std::string compact(const json& v) {
  if (v.is_number_float()) return fmt::format("{:.6g}", v.get<double>());
  if (v.is_array()) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + compact(v[i]);
    return s + "]";
  }
  return detail::message_dump(v);
}

std::vector<Row> rows() {
  std::vector<Row> out;
  const Scene defaults;
  for (const Field<Scene>& f : scene_fields()) {
    json d = f.get(defaults);
    const bool list = f.rule.type == FieldType::List;
    const std::string def = list ? fmt::format("{} {}s", d.size(), f.rule.entries->noun) : compact(d);
    out.push_back({f.path, type_name(f.rule), def, describe_range(f.rule), f.doc});
    if (list)
      for (const EntryField& ef : f.rule.entries->fields)
        out.push_back({f.path + ".N." + ef.path, type_name(ef.rule), compact(ef.def), describe_range(ef.rule), ef.doc});
  }
  return out;
}
} // namespace

json scene_to_json(const Scene& s) {
  json j = json::object();
  for (const Field<Scene>& f : scene_fields()) detail::set_at(j, f.path, f.get(s));
  return j;
}

std::string scene_fields_help() {
  std::vector<Row> rs = rows();
  size_t w[4] = {4, 4, 7, 5};
  for (auto& r : rs) {
    w[0] = std::max(w[0], r.path.size());
    w[1] = std::max(w[1], r.type.size());
    w[2] = std::max(w[2], std::min<size_t>(r.def.size(), 24));
    w[3] = std::max(w[3], r.range.size());
  }
  std::string out = fmt::format("{:<{}}  {:<{}}  {:<{}}  {:<{}}  {}\n", "field", w[0], "type", w[1],
                                "default", w[2], "range", w[3], "description");
  for (auto& r : rs)
    out += fmt::format("{:<{}}  {:<{}}  {:<{}}  {:<{}}  {}\n", r.path, w[0], r.type, w[1], r.def, w[2],
                       r.range, w[3], r.doc);
  return out;
}

std::string scene_fields_markdown() {
  std::string out = "| field | type | default | range | description |\n|---|---|---|---|---|\n";
  auto esc = [](std::string s) {
    std::string o;
    for (char c : s) o += c == '|' ? std::string("\\|") : std::string(1, c);
    return o;
  };
  for (auto& r : rows())
    out += fmt::format("| `{}` | {} | `{}` | {} | {} |\n", r.path, r.type, r.def, esc(r.range), esc(r.doc));
  return out;
}

} // namespace snell::scene
