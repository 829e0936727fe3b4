#include "engine/scene/cli_args.hpp"

#include <algorithm>
#include <cmath>
#include <charconv>
#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

#include "engine/core/error.hpp"

namespace snell::cli {

bool Args::has(const std::string& flag) const { return flags_.count(flag) != 0; }

std::optional<std::string> Args::value(const std::string& flag) const {
  auto it = flags_.find(flag);
  if (it == flags_.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

std::string Args::get(const std::string& flag, const std::string& fallback) const {
  return value(flag).value_or(fallback);
}

std::vector<std::string> Args::all(const std::string& flag) const {
  auto it = flags_.find(flag);
  return it == flags_.end() ? std::vector<std::string>{} : it->second;
}

std::optional<std::string> Args::positional(const std::string& name) const {
  auto it = named_.find(name);
  if (it == named_.end()) return std::nullopt;
  return it->second;
}

Parser::Parser(std::string program, std::string description)
    : program_(std::move(program)), description_(std::move(description)) {}

Parser& Parser::flag(std::string name, std::string placeholder, std::string help, bool repeatable) {
  flags_.push_back({std::move(name), std::move(placeholder), std::move(help), repeatable});
  return *this;
}

Parser& Parser::positional(std::string name, std::string help, bool required) {
  positionals_.push_back({std::move(name), std::move(help), required});
  return *this;
}

Parser& Parser::repeated_positional(std::string name, std::string help) {
  positionals_.push_back({std::move(name), std::move(help), false, true});
  return *this;
}

Parser& Parser::epilog(std::string text) {
  epilog_ = std::move(text);
  return *this;
}

const FlagSpec* Parser::find(std::string_view name) const {
  for (auto& f : flags_)
    if (f.name == name) return &f;
  return nullptr;
}

Args Parser::parse(const std::vector<std::string>& argv) const {
  Args out;
  bool only_positionals = false;
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (!only_positionals && (a == "--help" || a == "-h")) {
      out.help = true;
      return out;
    }
    if (!only_positionals && a == "--") {
      only_positionals = true;
      continue;
    }
    if (!only_positionals && a.size() > 1 && a[0] == '-') {
      if (a.size() < 3 || a[1] != '-')
        bad_input("{}: unknown option '{}' (see {} --help)", program_, a, program_);
      size_t eq = a.find('=');
      std::string name = a.substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
      const FlagSpec* f = find(name);
      if (!f) bad_input("{}: unknown option '--{}' (see {} --help)", program_, name, program_);
      if (!f->repeatable && out.flags_.count(name))
        bad_input("{}: option '--{}' given more than once", program_, name);
      auto& vals = out.flags_[name];
      if (f->placeholder.empty()) {
        if (eq != std::string::npos)
          bad_input("{}: option '--{}' takes no value, got '{}'", program_, name, a.substr(eq + 1));
        continue;
      }
      if (eq != std::string::npos) {
        vals.push_back(a.substr(eq + 1));
      } else {
        if (i + 1 >= argv.size())
          bad_input("{}: option '--{}' needs a value {}", program_, name, f->placeholder);
        vals.push_back(argv[++i]);
      }
      continue;
    }
    size_t k = out.positionals_.size();
    if (k >= positionals_.size() && !positionals_.empty() && positionals_.back().repeats) k = positionals_.size() - 1;
    else if (k >= positionals_.size())
      bad_input("{}: unexpected argument '{}' (see {} --help)", program_, a, program_);
    out.named_[positionals_[k].name] = a;
    out.positionals_.push_back(a);
  }
  for (size_t k = out.positionals_.size(); k < positionals_.size(); ++k)
    if (positionals_[k].required)
      bad_input("{}: missing argument <{}> (see {} --help)", program_, positionals_[k].name, program_);
  return out;
}

Args Parser::parse(int argc, const char* const* argv) const {
  std::vector<std::string> v;
  for (int i = 1; i < argc; ++i) v.emplace_back(argv[i]);
  return parse(v);
}

Args Parser::parse_or_exit(int argc, const char* const* argv) const {
  Args a = parse(argc, argv);
  if (a.help) {
    std::fputs(usage().c_str(), stdout);
    std::exit(0);
  }
  return a;
}

std::string Parser::usage() const {
  std::string line = "usage: " + program_ + " [options]";
  for (auto& p : positionals_)
    line += p.repeats ? " [" + p.name + " ...]" : p.required ? " <" + p.name + ">" : " [" + p.name + "]";
  std::string out = line + "\n";
  if (!description_.empty()) out += "\n" + description_ + "\n";
  std::vector<std::pair<std::string, std::string>> rows;
  for (auto& p : positionals_) rows.push_back({"<" + p.name + ">", p.help});
  size_t npos_rows = rows.size();
  for (auto& f : flags_) {
    std::string left = "--" + f.name + (f.placeholder.empty() ? "" : " " + f.placeholder);
    rows.push_back({left, f.help + (f.repeatable ? " (repeatable)" : "")});
  }
  rows.push_back({"-h, --help", "show this help and exit"});
  size_t w = 0;
  for (auto& r : rows) w = std::max(w, r.first.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    if (i == 0 && npos_rows) out += "\narguments:\n";
    if (i == npos_rows) out += "\noptions:\n";
    out += fmt::format("  {:<{}}  {}\n", rows[i].first, w, rows[i].second);
  }
  if (!epilog_.empty()) out += "\n" + epilog_ + (epilog_.back() == '\n' ? "" : "\n");
  return out;
}

Size parse_size(std::string_view text, std::string_view flag, int max_side) {
  auto fail = [&]() {
    bad_input("{} '{}': expected WIDTHxHEIGHT with each side in 1..{}, e.g. 1280x720", flag, text,
              max_side);
  };
  size_t x = text.find_first_of("xX");
  if (x == std::string_view::npos) fail();
  auto side = [&](std::string_view s) {
    if (s.empty() || s.size() > 9 ||
        !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
      fail();
    int v = 0;
    std::from_chars(s.data(), s.data() + s.size(), v);
    if (v < 1 || v > max_side) fail();
    return v;
  };
  return {side(text.substr(0, x)), side(text.substr(x + 1))};
}

int parse_int(std::string_view text, std::string_view flag, int min, int max) {
  int v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty())
    bad_input("{}: '{}' is not an integer", flag, text);
  if (v < min || v > max) bad_input("{}: {} is out of range {}..{}", flag, v, min, max);
  return v;
}

double parse_double(std::string_view text, std::string_view flag, double min, double max) {
  double v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty())
    bad_input("{}: '{}' is not a number", flag, text);
  if (!std::isfinite(v) || v < min || v > max) bad_input("{}: {} is out of range {}..{}", flag, text, min, max);
  return v;
}

} // namespace snell::cli
