#include "engine/scene/cli_args.hpp"

#include <algorithm>
#include <cmath>
#include <charconv>
#include <cstdio>
#include <cstdlib>

#include <CLI/CLI.hpp>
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

namespace {

// The option named at the start of a CLI11 message ("--out: 1 required FILE missing").
std::string option_in_message(std::string_view what) {
  size_t colon = what.find(':');
  if (colon == std::string_view::npos || what.substr(0, 2) != "--") return {};
  return std::string(what.substr(2, colon - 2));
}

// A switch's value when given bare; anything else means "--switch=VALUE".
constexpr const char* kBareSwitch = "(snell: bare switch)";

} // namespace

// Tokenizing, "--name=VALUE", "--" and option lookup are CLI11's; the checks
// it leaves to us (repeats, switch values, required positionals) and every
// message stay snell's, so each error names the program and the argument.
Args Parser::parse(const std::vector<std::string>& argv) const {
  CLI::App app{description_, program_};
  app.allow_extras(true);  // unknown options and extra arguments are reported below, in order
  app.set_help_flag("-h,--help", "show this help and exit");

  std::vector<std::vector<std::string>> flag_values(flags_.size());
  for (size_t i = 0; i < flags_.size(); ++i) {
    const FlagSpec& f = flags_[i];
    if (f.placeholder.empty()) {
      app.add_flag("--" + f.name + "{" + kBareSwitch + "}", flag_values[i], f.help);
    } else {
      app.add_option("--" + f.name, flag_values[i], f.help)
          ->type_name(f.placeholder)
          ->expected(1)
          ->allow_extra_args(false)
          ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    }
  }
  std::vector<std::vector<std::string>> pos_values(positionals_.size());
  for (size_t k = 0; k < positionals_.size(); ++k) {
    CLI::Option* o = app.add_option(positionals_[k].name, pos_values[k], positionals_[k].help);
    if (!positionals_[k].repeats) o->expected(1)->allow_extra_args(false);
  }

  // "--name=" with nothing after it: CLI11 would take the next word as the value.
  for (const std::string& a : argv) {
    if (a == "--") break;
    if (a.size() < 4 || a.compare(0, 2, "--") != 0 || a.back() != '=' || a.find('=') != a.size() - 1) continue;
    std::string name = a.substr(2, a.size() - 3);
    if (const FlagSpec* f = find(name)) {
      if (f->placeholder.empty()) bad_input("{}: option '--{}' takes no value, got ''", program_, name);
      bad_input("{}: option '--{}' needs a value {}", program_, name, f->placeholder);
    }
  }

  std::vector<std::string> reversed(argv.rbegin(), argv.rend());  // CLI11 consumes from the back
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    Args help;
    help.help = true;
    return help;
  } catch (const CLI::ArgumentMismatch& e) {
    std::string name = option_in_message(e.what());
    if (const FlagSpec* f = find(name); f && !f->placeholder.empty())
      bad_input("{}: option '--{}' needs a value {}", program_, name, f->placeholder);
    bad_input("{}: {} (see {} --help)", program_, e.what(), program_);
  } catch (const CLI::ParseError& e) {
    bad_input("{}: {} (see {} --help)", program_, e.what(), program_);
  }

  // What CLI11 did not match, and dash words it took as arguments ("---x", "-5"):
  // the first one on the command line is reported. After "--" everything is an argument.
  auto dashdash = std::find(argv.begin(), argv.end(), "--");
  auto first_bad = argv.end();
  auto note = [&](const std::string& token, bool only_if_dashed) {
    auto at = std::find(argv.begin(), argv.end(), token);
    bool dashed = token.size() > 1 && token[0] == '-' && at < dashdash;
    if ((dashed || !only_if_dashed) && at < first_bad) first_bad = at;
  };
  for (const std::string& extra : app.remaining())
    if (extra != "--") note(extra, false);  // CLI11 hands the separator back with allow_extras
  for (const auto& values : pos_values)
    for (const std::string& v : values) note(v, true);
  if (first_bad != argv.end()) {
    const std::string& t = *first_bad;
    if (t.size() < 2 || t[0] != '-' || first_bad > dashdash)
      bad_input("{}: unexpected argument '{}' (see {} --help)", program_, t, program_);
    if (t.size() < 3 || t[1] != '-' || t[2] == '-')
      bad_input("{}: unknown option '{}' (see {} --help)", program_, t, program_);
    bad_input("{}: unknown option '--{}' (see {} --help)", program_, t.substr(2, t.find('=') - 2), program_);
  }

  Args out;
  for (size_t i = 0; i < flags_.size(); ++i) {
    const FlagSpec& f = flags_[i];
    std::vector<std::string>& vals = flag_values[i];
    if (vals.empty()) continue;
    if (!f.repeatable && vals.size() > 1) bad_input("{}: option '--{}' given more than once", program_, f.name);
    if (f.placeholder.empty()) {
      for (const std::string& v : vals)
        if (v != kBareSwitch) bad_input("{}: option '--{}' takes no value, got '{}'", program_, f.name, v);
      vals.clear();
    }
    out.flags_[f.name] = std::move(vals);
  }
  for (size_t k = 0; k < positionals_.size(); ++k) {
    if (pos_values[k].empty()) {
      if (positionals_[k].required)
        bad_input("{}: missing argument <{}> (see {} --help)", program_, positionals_[k].name, program_);
      continue;
    }
    out.named_[positionals_[k].name] = pos_values[k].back();
    for (std::string& v : pos_values[k]) out.positionals_.push_back(std::move(v));
  }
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
