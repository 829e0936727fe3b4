#pragma once
// The command-line parser shared by every snell command, on top of CLI11.
// Flags and positionals are declared once; usage() (--help / -h) is generated
// from the declarations. Errors are snell::Error BadInput naming the flag.
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace snell::cli {

struct FlagSpec {
  std::string name;         // without dashes: "out" for --out
  std::string placeholder;  // value name shown in usage ("FILE"); empty = a switch without value
  std::string help;
  bool repeatable = false;  // may be given several times (e.g. --set)
};

struct PositionalSpec {
  std::string name;  // shown as <name>
  std::string help;
  bool required = true;
  bool repeats = false;  // the last positional only: takes every remaining argument
};

class Args {
public:
  bool help = false;  // --help or -h was given; the caller prints usage() and exits 0
  bool has(const std::string& flag) const;  // given at least once (switches and valued flags)
  // Last value of a valued flag, or fallback.
  std::string get(const std::string& flag, const std::string& fallback = "") const;
  std::optional<std::string> value(const std::string& flag) const;
  std::vector<std::string> all(const std::string& flag) const;  // every value, in order
  std::optional<std::string> positional(const std::string& name) const;
  const std::vector<std::string>& positionals() const { return positionals_; }

private:
  friend class Parser;
  std::map<std::string, std::vector<std::string>> flags_;
  std::map<std::string, std::string> named_;
  std::vector<std::string> positionals_;
};

class Parser {
public:
  Parser(std::string program, std::string description);
  Parser& flag(std::string name, std::string placeholder, std::string help, bool repeatable = false);
  Parser& positional(std::string name, std::string help, bool required = true);
  // Any number (zero or more) of trailing positionals, after the single ones.
  Parser& repeated_positional(std::string name, std::string help);
  // Text appended to usage(), e.g. "scene fields:\n" + scene::scene_fields_help().
  Parser& epilog(std::string text);

  // Accepts --name VALUE, --name=VALUE, switches, positionals and "--" (the rest
  // are positionals). With --help/-h it returns at once with help = true.
  Args parse(const std::vector<std::string>& argv) const;  // argv without the program name
  Args parse(int argc, const char* const* argv) const;     // skips argv[0]
  // parse(); on --help prints usage() to stdout and exits 0.
  Args parse_or_exit(int argc, const char* const* argv) const;

  std::string usage() const;

private:
  const FlagSpec* find(std::string_view name) const;
  std::string program_, description_, epilog_;
  std::vector<FlagSpec> flags_;
  std::vector<PositionalSpec> positionals_;
};

struct Size {
  int width = 0, height = 0;
};
// "1280x720" (also 'X'); each side 1..max_side. flag names the option in messages.
Size parse_size(std::string_view text, std::string_view flag = "--size", int max_side = 16384);

// A whole-string integer / finite number in [min, max]; errors name the flag and the text.
int parse_int(std::string_view text, std::string_view flag, int min, int max);
double parse_double(std::string_view text, std::string_view flag, double min, double max);

} // namespace snell::cli
