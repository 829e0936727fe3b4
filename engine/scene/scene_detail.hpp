#pragma once
// Internal to snell_scene: document-level validation and --set application.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace snell::scene::detail {

// JSON text of a value for a message. Invalid UTF-8 (possible in a --set
// value or a file) is replaced, not thrown as json::type_error (found by
// fuzzing: tests/fuzz/regressions/scene/).
inline std::string message_dump(const nlohmann::json& v) {
  return v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// The value at a dotted path ("material.type") inside doc, or nullptr.
inline const nlohmann::json* value_at(const nlohmann::json& doc, const std::string& path) {
  const nlohmann::json* cur = &doc;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!cur->is_object() || !cur->contains(part)) return nullptr;
    cur = &(*cur)[part];
    if (dot == std::string::npos) return cur;
    start = dot + 1;
  }
}

// doc[a][b]... = value for the dotted path "a.b...", creating objects.
inline void set_at(nlohmann::json& doc, const std::string& path, nlohmann::json value) {
  nlohmann::json* cur = &doc;
  size_t start = 0;
  for (size_t dot = path.find('.'); dot != std::string::npos; dot = path.find('.', start)) {
    cur = &(*cur)[path.substr(start, dot - start)];
    start = dot + 1;
  }
  (*cur)[path.substr(start)] = std::move(value);
}

// Checks every key of a scene document against the schema (unknown keys,
// types, ranges). ctx prefixes messages (the file name).
void validate_document(const nlohmann::json& doc, const std::string& ctx);

// Applies one "key.path=value" override to doc, checking the path and value.
void apply_override(nlohmann::json& doc, const std::string& text, const std::string& origin);

// Every field path plus section names ("camera", ...), for suggestions.
const std::vector<std::string>& known_paths();
// True when path names a section (a prefix of field paths), e.g. "camera".
bool is_section(const std::string& path);
// Throws "<ctx>: unknown field '<path>' (did you mean ...?)".
[[noreturn]] void unknown_field(const std::string& ctx, const std::string& path);

} // namespace snell::scene::detail
