// load_scene / load_scene_json: read, parse, override, validate, convert.
#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "engine/core/error.hpp"
#include "engine/scene/cube_update.hpp"
#include "engine/scene/motion.hpp"
#include "engine/scene/scene_detail.hpp"
#include "engine/scene/scene_schema.hpp"

#ifndef SNELL_ASSETS_DIR
#define SNELL_ASSETS_DIR "assets"
#endif

namespace snell::scene {
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

std::string read_file(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) bad_input("{}: scene file not found", file.string());
  if (fs::is_directory(file, ec)) bad_input("{}: is a directory, not a scene file", file.string());
  std::ifstream in(file, std::ios::binary);
  if (!in) bad_input("{}: cannot open scene file", file.string());
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Parser callback that rejects duplicate keys (nlohmann would keep the last silently).
class DuplicateKeyCheck {
public:
  explicit DuplicateKeyCheck(const std::string& origin) : origin_(origin) {}
  bool operator()(int /*depth*/, json::parse_event_t ev, json& parsed) {
    using E = json::parse_event_t;
    switch (ev) {
    case E::object_start: frames_.push_back({false}); break;
    case E::array_start: frames_.push_back({true}); break;
    case E::key: {
      Frame& f = frames_.back();
      f.key = parsed.get<std::string>();
      if (!f.seen.insert(f.key).second)
        bad_input("{}: duplicate key '{}'", origin_, path());
      break;
    }
    case E::object_end:
    case E::array_end:
      frames_.pop_back();
      [[fallthrough]];
    case E::value:
      if (!frames_.empty() && frames_.back().arr) ++frames_.back().index;
      break;
    }
    return true;
  }

private:
  struct Frame {
    bool arr;
    size_t index = 0;
    std::string key;
    std::set<std::string> seen;
  };
  std::string path() const {
    std::string p;
    for (const Frame& f : frames_)
      p += (p.empty() ? "" : ".") + (f.arr ? std::to_string(f.index) : f.key);
    return p;
  }
  const std::string& origin_;
  std::vector<Frame> frames_;
};

json parse_text(const std::string& text, const std::string& origin) {
  try {
    return json::parse(text, DuplicateKeyCheck(origin), /*allow_exceptions=*/true,
                       /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    // e.byte counts the characters read, the offending one included (1-based).
    size_t idx = std::min<size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    size_t line = 1 + static_cast<size_t>(std::count(text.begin(), text.begin() + idx, '\n'));
    size_t line_start = text.rfind('\n', idx == 0 ? std::string::npos : idx - 1);
    line_start = (line_start == std::string::npos || idx == 0) ? 0 : line_start + 1;
    size_t column = idx - line_start + 1;
    std::string what = e.what();
    size_t p = what.find("parse error");
    size_t colon = p == std::string::npos ? std::string::npos : what.find(": ", p);
    std::string detail = colon == std::string::npos ? what : what.substr(colon + 2);
    bad_input("{}:{}:{}: invalid JSON: {}", origin, line, column, detail);
  } catch (const json::out_of_range& e) {
    // A number that does not fit a double (found by fuzzing: 8e308). The
    // exception names the token but not its place: find it in the text.
    const std::string what = e.what();
    const size_t q0 = what.find('\''), q1 = q0 == std::string::npos ? q0 : what.find('\'', q0 + 1);
    const std::string token = q1 == std::string::npos ? std::string() : what.substr(q0 + 1, q1 - q0 - 1);
    const size_t at = token.empty() ? std::string::npos : text.find(token);
    if (at == std::string::npos) bad_input("{}: invalid JSON: number out of range ({})", origin, what);
    const size_t line = 1 + size_t(std::count(text.begin(), text.begin() + at, '\n'));
    const size_t line_start = text.rfind('\n', at == 0 ? std::string::npos : at - 1);
    const size_t column = at - (line_start == std::string::npos ? 0 : line_start + 1) + 1;
    bad_input("{}:{}:{}: invalid JSON: number {} is out of the range of a double (about +-1.8e308)", origin, line,
              column, token);
  }
}

// field names the value in messages ("environment.path", "objects.0.path").
std::string resolve_path(const std::string& p, const fs::path& base_dir, const std::string& ctx,
                         const std::string& field) {
  if (p.empty()) return p;
  const std::string var = "$assets";
  if (p == var || p.rfind(var + "/", 0) == 0) {
    std::string rest = p.size() > var.size() ? p.substr(var.size() + 1) : "";
    return (assets_dir() / rest).lexically_normal().string();
  }
  if (p[0] == '$')
    bad_input("{}: {} = \"{}\": unknown variable; only \"$assets/...\" is known", ctx, field, p);
  fs::path path(p);
  if (path.is_absolute()) return path.lexically_normal().string();
  fs::path base = base_dir.empty() ? fs::current_path() : fs::absolute(base_dir);
  return (base / path).lexically_normal().string();
}

std::string vec_text(const glm::dvec3& v) { return fmt::format("[{}, {}, {}]", v.x, v.y, v.z); }

// What one object's fields must agree on (each field alone passed its rule).
void check_object(const Scene& s, size_t i, const std::string& ctx) {
  const Object& o = s.objects[i];
  const Material& m = o.material;
  const std::string at = fmt::format("objects.{}", i);
  const std::string shape = to_string(o.shape);
  const bool sized = o.shape == Object::Shape::Box || o.shape == Object::Shape::Plane;
  if (!o.size.empty() && !sized)
    bad_input("{}: {}.size is for box and plane shapes; a {} has {}", ctx, at, shape,
              o.shape == Object::Shape::Sphere ? "radius" : "scale");
  const size_t want = o.shape == Object::Shape::Box ? 3 : 2;
  if (sized && !o.size.empty() && o.size.size() != want)
    bad_input("{}: {}.size has {} numbers; a {} takes {} ({})", ctx, at, o.size.size(), shape, want,
              want == 3 ? "[x, y, z]" : "[x, z]");
  if (o.shape == Object::Shape::Gltf && o.path.empty()) bad_input("{}: {}.shape = \"gltf\" needs {}.path", ctx, at, at);
  if (o.shape != Object::Shape::Gltf && !o.path.empty())
    bad_input("{}: {}.path is for shape \"gltf\"; this object is a {}", ctx, at, shape);
  if (m.metal == Material::Metal::Custom && m.ior_complex.empty())
    bad_input("{}: {}.material.metal = \"custom\" needs {}.material.ior_complex ([[n, k] x 3])", ctx, at, at);
  if (m.metal != Material::Metal::Custom && !m.ior_complex.empty())
    bad_input("{}: {}.material.ior_complex is given but material.metal = \"{}\"; set material.metal = \"custom\"",
              ctx, at, to_string(m.metal));
  if (m.alpha_to_coverage && s.render.msaa < 2)
    bad_input("{}: {}.material.alpha_to_coverage needs render.msaa = 4 (it is {})", ctx, at, s.render.msaa);
  if (!parse_cube_update(o.cube_map.update))
    bad_input("{}: {}.cube_map.update = \"{}\" is not one of: \"none\", \"every-frame\", \"faces-per-frame:K\" (K "
              "an integer in 1..6), \"once\"", ctx, at, o.cube_map.update);
  const bool reflects = m.type == Material::Type::Metal || m.type == Material::Type::Mirror ||
                        m.type == Material::Type::Glass || o.shape == Object::Shape::Gltf;
  if (o.cube_map.enabled() && !reflects)
    bad_input("{}: {}.cube_map.update = \"{}\": only metal, mirror and glass objects (or glTF models, for their metal "
              "and glass parts) reflect a cube map; {}.material.type is \"{}\"", ctx, at, o.cube_map.update, at,
              to_string(m.type));
  const bool planar_mirror = s.techniques.planar_mirrors && o.shape == Object::Shape::Plane &&
                             m.type == Material::Type::Mirror && m.roughness == 0;
  if (planar_mirror && o.motion.moves())
    bad_input("{}: {}.motion: a plane mirror (techniques.planar_mirrors) cannot move: its mirrored view is set up "
              "once; remove the motion or set techniques.planar_mirrors = false", ctx, at);
  if (!o.motion.path.empty() && motion_path_length(o.motion) <= 0)
    bad_input("{}: {}.motion.path: its {} points are all the same; a path needs some length", ctx, at,
              o.motion.path.size());
  if (!o.name.empty())
    for (size_t j = 0; j < i; ++j)
      if (s.objects[j].name == o.name)
        bad_input("{}: {}.name = \"{}\" is also objects.{}.name; names must be unique", ctx, at, o.name, j);
}

void check_cross_fields(const Scene& s, const std::string& ctx) {
  const Camera& c = s.camera;
  if (!(c.far > c.near))
    bad_input("{}: camera.far = {} must be greater than camera.near = {}", ctx, c.far, c.near);
  if (c.position == c.target)
    bad_input("{}: camera.position and camera.target are both {}; they must differ", ctx,
              vec_text(c.position));
  const glm::dvec3 d = c.target - c.position;
  if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z) || !std::isfinite(glm::length(d)))
    bad_input("{}: camera.target - camera.position = {} overflows double precision (camera.position = {}, "
              "camera.target = {}); keep coordinates within +-1e150 m",
              ctx, vec_text(d), vec_text(c.position), vec_text(c.target));
  glm::dvec3 view = glm::normalize(d);
  if (glm::length(glm::cross(view, glm::normalize(c.up))) < 1e-6)
    bad_input("{}: camera.up = {} is parallel to the view direction {} (target - position)", ctx,
              vec_text(c.up), vec_text(view));
  if (s.environment.type == Environment::Type::Exr && s.environment.path.empty())
    bad_input("{}: environment.type = \"exr\" needs environment.path (an EXR file)", ctx);
  for (size_t i = 0; i < s.objects.size(); ++i) check_object(s, i, ctx);
  if (!c.gltf_object.empty()) {
    bool found = false;
    for (const Object& o : s.objects) found = found || (o.name == c.gltf_object && o.shape == Object::Shape::Gltf);
    if (!found)
      bad_input("{}: camera.gltf_object = \"{}\" is not the name of an object of shape \"gltf\"", ctx, c.gltf_object);
  }
}
} // namespace

fs::path assets_dir() {
  const char* env = std::getenv("SNELL_ASSETS_DIR");
  if (env && *env) return fs::path(env).lexically_normal();
  return fs::path(SNELL_ASSETS_DIR).lexically_normal();
}

Scene load_scene_json(const json& j, const std::string& origin, const std::vector<std::string>& overrides,
                      const fs::path& base_dir) {
  json doc = j;
  if (!doc.is_object()) bad_input("{}: a scene must be a JSON object, got {}", origin, doc.type_name());
  for (const std::string& o : overrides) detail::apply_override(doc, o, origin);
  detail::validate_document(doc, origin);

  Scene s;
  for (const Field<Scene>& f : scene_fields())
    if (const json* v = detail::value_at(doc, f.path)) f.set(s, *v);
  s.environment.path = resolve_path(s.environment.path, base_dir, origin, "environment.path");
  for (size_t i = 0; i < s.objects.size(); ++i) {
    Object& o = s.objects[i];
    o.path = resolve_path(o.path, base_dir, origin, fmt::format("objects.{}.path", i));
    if (o.material.texture != "checker")
      o.material.texture = resolve_path(o.material.texture, base_dir, origin, fmt::format("objects.{}.material.texture", i));
    // Glass and mirrors are sharp unless a roughness is given (the field's default is the opaque materials').
    using T = Material::Type;
    const json& entry = doc.at("objects").at(i);
    const json* material = entry.is_object() ? detail::value_at(entry, "material") : nullptr;
    const bool given = material && detail::value_at(*material, "roughness");
    if ((o.material.type == T::Glass || o.material.type == T::Mirror) && !given) o.material.roughness = 0.0;
  }
  if (s.water.model == Water::Model::None) s.water.enabled = false;  // one switch for the renderer
  check_cross_fields(s, origin);
  return s;
}

Scene load_scene_text(const std::string& text, const std::string& origin, const std::vector<std::string>& overrides,
                      const fs::path& base_dir) {
  return load_scene_json(parse_text(text, origin), origin, overrides, base_dir);
}

Scene load_scene(const fs::path& file, const std::vector<std::string>& overrides) {
  Scene s = load_scene_text(read_file(file), file.string(), overrides, fs::absolute(file).parent_path());
  s.source = fs::absolute(file).lexically_normal();
  return s;
}

} // namespace snell::scene
