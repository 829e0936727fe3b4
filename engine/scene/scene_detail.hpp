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
