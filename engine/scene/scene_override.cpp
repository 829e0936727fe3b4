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

void apply_wave_override(json& doc, const std::vector<std::string>& parts, const json& value,
                         const std::string& key, const std::string& ctx, const std::string& origin) {
  // parts = {"water", "waves", N, field}
  const Field<Scene>* list = find_scene_field("water.waves");
  if (parts.size() != 4 || !all_digits(parts[2]))
    bad_input("{}: '{}' is not a field; use water.waves=[...] or water.waves.N.<field> with N an "
              "index", ctx, key);
  const Field<Wave>* f = find_wave_field(parts[3]);
  if (!f) {
    std::vector<std::string> names;
    for (auto& w : wave_fields()) names.push_back(w.path);
    std::string s = suggest(parts[3], names);
    bad_input("{}: unknown field '{}'{}", ctx, key,
              s.empty() ? fmt::format(" (wave fields: {})", fmt::join(names, ", "))
                        : fmt::format(" (did you mean 'water.waves.{}.{}'?)", parts[2], s));
  }
  check_value(f->rule, value, key, ctx);
  json& water = object_at(doc, parts, 1, origin);
  if (!water.contains("waves")) water["waves"] = list->get(Scene{});  // the default set
  json& waves = water["waves"];
  if (!waves.is_array()) bad_input("{}: water.waves must be an array, got {}", origin, detail::message_dump(waves));
  size_t idx = std::stoul(parts[2]);
  if (idx > waves.size() || idx >= static_cast<size_t>(*list->rule.hi))
    bad_input("{}: index {} out of range: water.waves has {} entries (index {} appends one)", ctx,
              idx, waves.size(), waves.size());
  if (idx == waves.size()) waves.push_back(json::object());
  if (!waves[idx].is_object())
    bad_input("{}: water.waves.{} must be an object, got {}", origin, idx, detail::message_dump(waves[idx]));
  waves[idx][parts[3]] = value;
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
  if (parts.size() > 2 && parts[0] == "water" && parts[1] == "waves") {
    apply_wave_override(doc, parts, value, key, ctx, origin);
    return;
  }
  if (is_section(key))
    bad_input("{}: '{}' is a section; set one of its fields (e.g. {}.<field>=value)", ctx, key, key);
  unknown_field(ctx, key);
}

} // namespace snell::scene::detail
