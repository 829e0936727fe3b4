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
  if (s.size() > 80) s = s.substr(0, 77) + "...";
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
  else if (rule.type == FieldType::WaveList) want = "an array of wave objects";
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

std::string type_name(const FieldRule& rule) {
  switch (rule.type) {
  case FieldType::Number: return "number";
  case FieldType::Integer: return "integer";
  case FieldType::Bool: return "bool";
  case FieldType::String: return "string";
  case FieldType::Enum: return "enum";
  case FieldType::Vec3: return "vec3";
  case FieldType::WaveList: return "waves";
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
    return rule.normalize ? "non-zero (normalised)" : rule.nonzero ? "non-zero" : "finite";
  case FieldType::WaveList:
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
      zero = zero && x == 0.0;
    }
    if (rule.nonzero && zero) range_error(rule, v, path, ctx);
    return;
  }
  case FieldType::WaveList: {
    if (!v.is_array()) type_error(rule, v, path, ctx);
    if (!in_range(rule, static_cast<double>(v.size())))
      bad_input("{}: {} has {} entries; allowed: {}", ctx, path, v.size(), describe_range(rule));
    std::vector<std::string> names;
    for (auto& f : wave_fields()) names.push_back(f.path);
    for (size_t i = 0; i < v.size(); ++i) {
      std::string ep = fmt::format("{}.{}", path, i);
      if (!v[i].is_object())
        bad_input("{}: {} must be an object with fields {}, got {}", ctx, ep,
                  fmt::join(names, ", "), short_dump(v[i]));
      for (auto& [k, val] : v[i].items()) {
        const Field<Wave>* f = find_wave_field(k);
        if (!f) {
          std::string s = suggest(k, names);
          bad_input("{}: unknown field '{}.{}'{}", ctx, ep, k,
                    s.empty() ? fmt::format(" (known: {})", fmt::join(names, ", "))
                              : fmt::format(" (did you mean '{}.{}'?)", ep, s));
        }
        check_value(f->rule, val, ep + "." + k, ctx);
      }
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
