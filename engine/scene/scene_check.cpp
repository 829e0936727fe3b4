// Value checks driven by a FieldRule, range descriptions and "did you mean".
#include <algorithm>
#include <cmath>
#include <string_view>

#include <fmt/format.h>

#include "engine/core/error.hpp"
#include "engine/scene/scene_detail.hpp"
#include "engine/scene/scene_schema.hpp"

namespace snell::scene {
namespace {
using json = nlohmann::json;

std::string short_dump(const json& v) {
  std::string s = detail::message_dump(v);
  if (s.size() > 80) s.replace(77, std::string::npos, "...");  // in place (GCC 12 warns, wrongly, of substr + "...")
  return s;
}

std::string num_text(double x) { return fmt::format("{}", x); }

bool in_range(const FieldRule& r, double x) {
  if (r.lo && (r.lo_open ? !(x > *r.lo) : !(x >= *r.lo))) return false;
  if (r.hi && (r.hi_open ? !(x < *r.hi) : !(x <= *r.hi))) return false;
  return true;
}

std::string bounds_text(const FieldRule& r) {
  if (r.lo && r.hi)
    return fmt::format("{}{}, {}{}", r.lo_open ? "(" : "[", num_text(*r.lo), num_text(*r.hi),
                       r.hi_open ? ")" : "]");
  if (r.lo) return fmt::format("{} {}", r.lo_open ? ">" : ">=", num_text(*r.lo));
  if (r.hi) return fmt::format("{} {}", r.hi_open ? "<" : "<=", num_text(*r.hi));
  return "";
}

[[noreturn]] void type_error(const FieldRule& rule, const json& v, const std::string& path,
                             const std::string& ctx) {
  std::string want = type_name(rule);
  if (rule.type == FieldType::Vec3) want = "an array of 3 numbers";
  else if (rule.type == FieldType::List) want = fmt::format("an array of {} objects", rule.entries->noun);
  else if (rule.type == FieldType::Numbers)
    want = rule.min_len == rule.max_len ? fmt::format("an array of {} numbers (or [])", rule.min_len)
                                        : fmt::format("an array of {} to {} numbers (or [])", rule.min_len, rule.max_len);
  else if (rule.type == FieldType::ComplexIor) want = "an array of 3 [n, k] pairs (R, G, B), or []";
  else if (rule.type == FieldType::Points)
    want = fmt::format("an array of {} to {} [x, y, z] points (or [])", rule.min_len, rule.max_len);
  else if (rule.type == FieldType::Enum) want = "a string, one of " + describe_range(rule);
  else if (rule.type == FieldType::Integer) want = "an integer";
  else want = "a " + want;
  bad_input("{}: {} must be {}, got {}", ctx, path, want, short_dump(v));
}

[[noreturn]] void range_error(const FieldRule& rule, const json& v, const std::string& path,
                              const std::string& ctx) {
  bad_input("{}: {} = {} is out of range; allowed: {}", ctx, path, short_dump(v),
            describe_range(rule));
}

// Optimal string alignment distance (Levenshtein plus adjacent transpositions).
size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t cost = a[i - 1] != b[j - 1] ? 1 : 0;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

bool is_subsequence(std::string_view small, std::string_view big) {
  size_t i = 0;
  for (char c : big)
    if (i < small.size() && small[i] == c) ++i;
  return i == small.size();
}

std::pair<std::string_view, std::string_view> split_leaf(std::string_view p) {
  size_t dot = p.rfind('.');
  if (dot == std::string_view::npos) return {"", p};
  return {p.substr(0, dot), p.substr(dot + 1)};
}
} // namespace

void check_entry(const EntrySchema& schema, const json& obj, const std::string& entry_path, const std::string& prefix,
                 const std::string& ctx) {
  for (auto& [k, val] : obj.items()) {
    const std::string rel = prefix.empty() ? k : prefix + "." + k;
    const std::string full = entry_path + "." + rel;
    if (const EntryField* f = schema.find(rel)) {
      check_value(f->rule, val, full, ctx);
    } else if (schema.is_section(rel)) {
      if (!val.is_object()) bad_input("{}: {} must be an object (a section), got {}", ctx, full, short_dump(val));
      check_entry(schema, val, entry_path, rel, ctx);
    } else {
      const auto known = schema.known();
      const std::string s = suggest(rel, known);
      bad_input("{}: unknown field '{}'{}", ctx, full,
                s.empty() ? fmt::format(" ({} fields: {})", schema.noun, fmt::join(known, ", "))
                          : fmt::format(" (did you mean '{}.{}'?)", entry_path, s));
    }
  }
}

std::string type_name(const FieldRule& rule) {
  switch (rule.type) {
  case FieldType::Number: return "number";
  case FieldType::Integer: return "integer";
  case FieldType::Bool: return "bool";
  case FieldType::String: return "string";
  case FieldType::Enum: return "enum";
  case FieldType::Vec3: return "vec3";
  case FieldType::Numbers: return "numbers";
  case FieldType::ComplexIor: return "complex3";
  case FieldType::Points: return "points";
  case FieldType::List: return "list";
  }
  return "?";
}

std::string describe_range(const FieldRule& rule) {
  switch (rule.type) {
  case FieldType::Number: return rule.lo || rule.hi ? bounds_text(rule) : "any finite";
  case FieldType::Integer:
    return rule.pow2 ? "power of two in " + bounds_text(rule) : bounds_text(rule);
  case FieldType::Enum: {
    std::string s;
    for (auto& c : rule.choices) s += (s.empty() ? "" : " | ") + c;
    return s;
  }
  case FieldType::Vec3:
    if (rule.lo || rule.hi) return "each " + bounds_text(rule);
    return rule.normalize ? "non-zero (normalised)" : rule.nonzero ? "non-zero" : "finite";
  case FieldType::Numbers:
    return fmt::format("[] or {}{} numbers, each {}", rule.min_len,
                       rule.max_len == rule.min_len ? "" : fmt::format(" or {}", rule.max_len), bounds_text(rule));
  case FieldType::ComplexIor: return "n > 0, k >= 0";
  case FieldType::Points:
    return fmt::format("[] or {} to {} points, each coordinate {}", rule.min_len, rule.max_len,
                       rule.lo || rule.hi ? bounds_text(rule) : "finite");
  case FieldType::List:
    return fmt::format("{}..{} entries", num_text(rule.lo.value_or(0)), num_text(rule.hi.value_or(0)));
  case FieldType::Bool: return "true | false";
  case FieldType::String: return "";
  }
  return "";
}

void check_value(const FieldRule& rule, const json& v, const std::string& path, const std::string& ctx) {
  switch (rule.type) {
  case FieldType::Number: {
    if (!v.is_number()) type_error(rule, v, path, ctx);
    double x = v.get<double>();
    if (!std::isfinite(x) || !in_range(rule, x)) range_error(rule, v, path, ctx);
    return;
  }
  case FieldType::Integer: {
    if (!v.is_number_integer()) type_error(rule, v, path, ctx);
    double x = v.get<double>();
    if (!in_range(rule, x)) range_error(rule, v, path, ctx);
    if (rule.pow2) {
      uint64_t u = v.get<uint64_t>();
      if ((u & (u - 1)) != 0) range_error(rule, v, path, ctx);
    }
    return;
  }
  case FieldType::Bool:
    if (!v.is_boolean()) type_error(rule, v, path, ctx);
    return;
  case FieldType::String:
    if (!v.is_string()) type_error(rule, v, path, ctx);
    return;
  case FieldType::Enum: {
    if (!v.is_string()) type_error(rule, v, path, ctx);
    auto s = v.get<std::string>();
    if (std::find(rule.choices.begin(), rule.choices.end(), s) == rule.choices.end())
      bad_input("{}: {} = {} is not one of: {}", ctx, path, short_dump(v), describe_range(rule));
    return;
  }
  case FieldType::Vec3: {
    if (!v.is_array() || v.size() != 3) type_error(rule, v, path, ctx);
    bool zero = true;
    for (auto& e : v) {
      if (!e.is_number()) type_error(rule, v, path, ctx);
      double x = e.get<double>();
      if (!std::isfinite(x)) range_error(rule, v, path, ctx);
      if (!in_range(rule, x)) range_error(rule, v, path, ctx);
      zero = zero && x == 0.0;
    }
    if (rule.nonzero && zero) range_error(rule, v, path, ctx);
    return;
  }
  case FieldType::Numbers: {
    // [] stands for the default (what scene_to_json writes for an absent size).
    if (!v.is_array() || (!v.empty() && (v.size() < rule.min_len || v.size() > rule.max_len)))
      type_error(rule, v, path, ctx);
    for (auto& e : v) {
      if (!e.is_number()) type_error(rule, v, path, ctx);
      const double x = e.get<double>();
      if (!std::isfinite(x) || !in_range(rule, x)) range_error(rule, v, path, ctx);
    }
    return;
  }
  case FieldType::ComplexIor: {
    if (!v.is_array() || (v.size() != 3 && !v.empty())) type_error(rule, v, path, ctx);  // [] = none
    for (auto& p : v) {
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) type_error(rule, v, path, ctx);
      const double n = p[0].get<double>(), k = p[1].get<double>();
      if (!std::isfinite(n) || !std::isfinite(k) || !(n > 0) || !(k >= 0)) range_error(rule, v, path, ctx);
    }
    return;
  }
  case FieldType::Points: {
    if (!v.is_array() || (!v.empty() && (v.size() < rule.min_len || v.size() > rule.max_len)))
      type_error(rule, v, path, ctx);
    for (auto& p : v) {
      if (!p.is_array() || p.size() != 3) type_error(rule, v, path, ctx);
      for (auto& e : p) {
        if (!e.is_number()) type_error(rule, v, path, ctx);
        const double x = e.get<double>();
        if (!std::isfinite(x) || !in_range(rule, x)) range_error(rule, v, path, ctx);
      }
    }
    return;
  }
  case FieldType::List: {
    if (!v.is_array()) type_error(rule, v, path, ctx);
    if (!in_range(rule, static_cast<double>(v.size())))
      bad_input("{}: {} has {} entries; allowed: {}", ctx, path, v.size(), describe_range(rule));
    for (size_t i = 0; i < v.size(); ++i) {
      const std::string ep = fmt::format("{}.{}", path, i);
      if (!v[i].is_object())
        bad_input("{}: {} must be an object with fields {}, got {}", ctx, ep, fmt::join(rule.entries->known(), ", "),
                  short_dump(v[i]));
      check_entry(*rule.entries, v[i], ep, "", ctx);
    }
    return;
  }
  }
}

std::string suggest(const std::string& unknown, const std::vector<std::string>& known) {
  auto [parent, leaf] = split_leaf(unknown);
  bool any_sibling = std::any_of(known.begin(), known.end(),
                                 [&, p = parent](const std::string& k) { return split_leaf(k).first == p; });
  std::string best;
  size_t best_d = SIZE_MAX;
  for (const std::string& k : known) {
    auto [kp, kl] = split_leaf(k);
    if (any_sibling && kp != parent) continue;
    std::string_view a = any_sibling ? leaf : std::string_view(unknown);
    std::string_view b = any_sibling ? kl : std::string_view(k);
    size_t d = edit_distance(a, b);
    bool close = d <= std::max<size_t>(1, std::min(a.size(), b.size()) / 3) ||
                 (a.size() >= 3 && (is_subsequence(a, b) || is_subsequence(b, a)));
    if (close && d < best_d) best_d = d, best = k;
  }
  return best;
}

} // namespace snell::scene
