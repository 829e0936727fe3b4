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

enum class FieldType { Number, Integer, Bool, String, Enum, Vec3, WaveList };

struct FieldRule {
  FieldType type = FieldType::Number;
  std::optional<double> lo, hi;  // numeric bounds (Number, Integer, WaveList size)
  bool lo_open = false, hi_open = false;
  std::vector<std::string> choices;  // Enum values
  bool nonzero = false;    // Vec3 must not be (0,0,0)
  bool normalize = false;  // Vec3 is stored normalised
  bool pow2 = false;       // Integer must be a power of two
};

// Owner is Scene (scene_fields) or Wave (wave_fields, paths relative to an entry).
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

// Field by exact path, or nullptr.
const Field<Scene>* find_scene_field(const std::string& path);
const Field<Wave>* find_wave_field(const std::string& name);

// Throws snell::Error BadInput "<ctx>: <path> = <value> ..." if v breaks the rule.
void check_value(const FieldRule& rule, const nlohmann::json& v, const std::string& path,
                 const std::string& ctx);

// "number", "integer", "enum", "vec3", ...
std::string type_name(const FieldRule& rule);
// "(0, 180)", ">= 0", "power of two in [16, 4096]", "sines | gerstner | fft", "" if any.
std::string describe_range(const FieldRule& rule);

// Closest known path by edit distance, or "" when nothing is close.
std::string suggest(const std::string& unknown, const std::vector<std::string>& known);

} // namespace snell::scene
