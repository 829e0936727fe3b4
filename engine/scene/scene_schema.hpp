#pragma once
// The declarative scene schema: one row per field. Everything that knows about
// scene fields (validation, --set, conversion to structs, scene_to_json, the
// help table) iterates these rows; nothing is written per field elsewhere.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/scene/scene.hpp"

namespace snell::scene {

// Vec3: 3 numbers (each within lo..hi if given); Numbers: min_len..max_len
// numbers within lo..hi; ComplexIor: 3 x [n > 0, k >= 0]; Points: [] or
// min_len..max_len arrays of 3 finite numbers, each within lo..hi; List: an
// array of entries (objects) whose fields are `entries`, its size within lo..hi.
enum class FieldType { Number, Integer, Bool, String, Enum, Vec3, Numbers, ComplexIor, Points, List };

struct EntrySchema;

struct FieldRule {
  FieldType type = FieldType::Number;
  std::optional<double> lo, hi;  // numeric bounds (Number, Integer, Vec3 and Numbers elements, List size)
  bool lo_open = false, hi_open = false;
  std::vector<std::string> choices;  // Enum values
  bool nonzero = false;    // Vec3 must not be (0,0,0)
  bool normalize = false;  // Vec3 is stored normalised
  bool pow2 = false;       // Integer must be a power of two
  size_t min_len = 0, max_len = 0;      // Numbers, Points
  const EntrySchema* entries = nullptr;  // List
};

// The fields of one list entry (a wave, an object), paths relative to the
// entry ("amplitude_m", "material.type"), with each field's default.
struct EntryField {
  std::string path;
  FieldRule rule;
  std::string doc;
  nlohmann::json def;
};
struct EntrySchema {
  std::string noun;  // "wave", "object"
  std::vector<EntryField> fields;
  const EntryField* find(const std::string& path) const;
  // True when path is a section of the entry ("material").
  bool is_section(const std::string& path) const;
  // Field paths and section names, for suggestions.
  std::vector<std::string> known() const;
};

// Owner is Scene (scene_fields), Wave or Object (paths relative to an entry).
template <class Owner>
struct Field {
  std::string path;  // dotted, e.g. "camera.fov_y_deg"
  FieldRule rule;
  std::string doc;
  std::function<nlohmann::json(const Owner&)> get;
  // Called with a value that passed check_value(); env/path resolution happens later.
  std::function<void(Owner&, const nlohmann::json&)> set;
};

const std::vector<Field<Scene>>& scene_fields();
const std::vector<Field<Wave>>& wave_fields();
const std::vector<Field<Object>>& object_fields();

// Field by exact path, or nullptr.
const Field<Scene>* find_scene_field(const std::string& path);

// The list field (water.waves, objects) whose entries key names, e.g.
// "objects" for "objects.2.material.type", or nullptr.
const Field<Scene>* find_list_field_prefix(const std::string& key);

// Throws snell::Error BadInput "<ctx>: <path> = <value> ..." if v breaks the rule.
void check_value(const FieldRule& rule, const nlohmann::json& v, const std::string& path,
                 const std::string& ctx);

// Checks the fields of one list entry (obj, at entry_path such as "objects.2";
// prefix: the section inside it being walked, "" at the top).
void check_entry(const EntrySchema& schema, const nlohmann::json& obj, const std::string& entry_path,
                 const std::string& prefix, const std::string& ctx);

// "number", "integer", "enum", "vec3", ...
std::string type_name(const FieldRule& rule);
// "(0, 180)", ">= 0", "power of two in [16, 4096]", "sines | gerstner | fft", "" if any.
std::string describe_range(const FieldRule& rule);

// Closest known path by edit distance, or "" when nothing is close.
std::string suggest(const std::string& unknown, const std::vector<std::string>& known);

} // namespace snell::scene
