// Document-level validation: walks a scene JSON object against the schema.
#include <algorithm>

#include <fmt/format.h>

#include "engine/core/error.hpp"
#include "engine/scene/scene_detail.hpp"
#include "engine/scene/scene_schema.hpp"

namespace snell::scene::detail {
namespace {
using json = nlohmann::json;

void walk(const json& obj, const std::string& prefix, const std::string& ctx) {
  for (auto& [k, v] : obj.items()) {
    std::string path = prefix.empty() ? k : prefix + "." + k;
    if (const Field<Scene>* f = find_scene_field(path)) {
      check_value(f->rule, v, path, ctx);
    } else if (is_section(path)) {
      if (!v.is_object())
        bad_input("{}: {} must be an object (a section), got {}", ctx, path, detail::message_dump(v));
      walk(v, path, ctx);
    } else {
      unknown_field(ctx, path);
    }
  }
}
} // namespace

const std::vector<std::string>& known_paths() {
  static const std::vector<std::string> paths = [] {
    std::vector<std::string> p;
    for (auto& f : scene_fields()) {
      p.push_back(f.path);
      for (size_t dot = f.path.find('.'); dot != std::string::npos; dot = f.path.find('.', dot + 1)) {
        std::string sec = f.path.substr(0, dot);
        if (std::find(p.begin(), p.end(), sec) == p.end()) p.push_back(sec);
      }
    }
    return p;
  }();
  return paths;
}

bool is_section(const std::string& path) {
  for (auto& f : scene_fields())
    if (f.path.size() > path.size() && f.path.compare(0, path.size(), path) == 0 &&
        f.path[path.size()] == '.')
      return true;
  return false;
}

void unknown_field(const std::string& ctx, const std::string& path) {
  std::string s = suggest(path, known_paths());
  if (!s.empty()) bad_input("{}: unknown field '{}' (did you mean '{}'?)", ctx, path, s);
  bad_input("{}: unknown field '{}' (see --help for the field list)", ctx, path);
}

void validate_document(const json& doc, const std::string& ctx) {
  if (!doc.is_object()) bad_input("{}: a scene must be a JSON object, got {}", ctx, doc.type_name());
  walk(doc, "", ctx);
}

} // namespace snell::scene::detail
