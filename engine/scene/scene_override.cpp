// --set overrides: "key.path=value" applied to the scene JSON before validation.
#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "engine/core/error.hpp"
#include "engine/scene/scene_detail.hpp"
#include "engine/scene/scene_schema.hpp"

namespace snell::scene::detail {
namespace {
using json = nlohmann::json;

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t start = 0;
  for (size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == sep) out.push_back(s.substr(start, i - start)), start = i + 1;
  return out;
}

// The object at parts[0..n) inside doc, created if absent.
json& object_at(json& doc, const std::vector<std::string>& parts, size_t n, const std::string& origin) {
  json* cur = &doc;
  std::string path;
  for (size_t i = 0; i < n; ++i) {
    path += (i ? "." : "") + parts[i];
    json& next = (*cur)[parts[i]];
    if (next.is_null()) next = json::object();
    if (!next.is_object())
      bad_input("{}: {} must be an object (a section), got {}", origin, path, detail::message_dump(next));
    cur = &next;
  }
  return *cur;
}

bool all_digits(const std::string& s) {
  return !s.empty() && s.size() < 10 &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

// key = "<list>.N.<entry field>", e.g. water.waves.0.amplitude_m or
// objects.1.material.type. Index N may be the list's size (appends an entry
// with every other field at its default).
void apply_list_override(json& doc, const Field<Scene>& list, const json& value, const std::string& key,
                         const std::string& ctx, const std::string& origin) {
  const EntrySchema& schema = *list.rule.entries;
  const std::string rest = key.substr(list.path.size() + 1);
  const size_t dot = rest.find('.');
  const std::string index = rest.substr(0, dot);
  if (dot == std::string::npos || !all_digits(index))
    bad_input("{}: '{}' is not a field; use {}=[...] or {}.N.<field> with N an index", ctx, key, list.path,
              list.path);
  const std::string field = rest.substr(dot + 1);
  const EntryField* f = schema.find(field);
  if (!f) {
    if (schema.is_section(field))
      bad_input("{}: '{}' is a section; set one of its fields (e.g. {}.<field>=value)", ctx, key, key);
    const auto known = schema.known();
    const std::string s = suggest(field, known);
    bad_input("{}: unknown field '{}'{}", ctx, key,
              s.empty() ? fmt::format(" ({} fields: {})", schema.noun, fmt::join(known, ", "))
                        : fmt::format(" (did you mean '{}.{}.{}'?)", list.path, index, s));
  }
  check_value(f->rule, value, key, ctx);
  const std::vector<std::string> parts = split(list.path, '.');
  json& parent = object_at(doc, parts, parts.size() - 1, origin);
  if (!parent.contains(parts.back())) parent[parts.back()] = list.get(Scene{});  // the default list
  json& entries = parent[parts.back()];
  if (!entries.is_array())
    bad_input("{}: {} must be an array, got {}", origin, list.path, detail::message_dump(entries));
  const size_t idx = std::stoul(index);
  if (idx > entries.size() || idx >= static_cast<size_t>(*list.rule.hi))
    bad_input("{}: index {} out of range: {} has {} entries (index {} appends one)", ctx, idx, list.path,
              entries.size(), entries.size());
  if (idx == entries.size()) entries.push_back(json::object());
  if (!entries[idx].is_object())
    bad_input("{}: {}.{} must be an object, got {}", origin, list.path, idx, detail::message_dump(entries[idx]));
  const std::vector<std::string> fparts = split(field, '.');
  object_at(entries[idx], fparts, fparts.size() - 1, fmt::format("{}: {}.{}", origin, list.path, idx))[fparts.back()] =
      value;
}
} // namespace

void apply_override(json& doc, const std::string& text, const std::string& origin) {
  size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    bad_input("{}: --set '{}': expected key.path=value (e.g. camera.fov_y_deg=45)", origin, text);
  std::string key = text.substr(0, eq);
  std::string raw = text.substr(eq + 1);
  json value = json::parse(raw, nullptr, /*allow_exceptions=*/false);
  if (value.is_discarded()) value = raw;  // bare word: water.model=fft
  std::string ctx = fmt::format("{}: --set '{}'", origin, text);
  if (!doc.is_object()) bad_input("{}: a scene must be a JSON object, got {}", origin, doc.type_name());

  std::vector<std::string> parts = split(key, '.');
  if (const Field<Scene>* f = find_scene_field(key)) {
    check_value(f->rule, value, key, ctx);
    object_at(doc, parts, parts.size() - 1, origin)[parts.back()] = value;
    return;
  }
  if (const Field<Scene>* list = find_list_field_prefix(key)) {
    apply_list_override(doc, *list, value, key, ctx, origin);
    return;
  }
  if (is_section(key))
    bad_input("{}: '{}' is a section; set one of its fields (e.g. {}.<field>=value)", ctx, key, key);
  unknown_field(ctx, key);
}

} // namespace snell::scene::detail
