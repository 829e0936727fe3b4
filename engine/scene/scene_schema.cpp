// The scene schema table: every field of a scene file, in one place.
// Defaults are not repeated here: they come from the struct initialisers in
// scene.hpp (the table reads them through each row's getter from Scene{}).
#include "engine/scene/scene_schema.hpp"
#include "engine/scene/scene_detail.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

namespace snell::scene {
namespace {
using json = nlohmann::json;

// ---- value <-> JSON --------------------------------------------------------
json to_j(double v) { return v; }
json to_j(int v) { return v; }
json to_j(uint32_t v) { return v; }
json to_j(bool v) { return v; }
json to_j(const std::string& v) { return v; }
json to_j(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

void from_j(const json& j, double& v) { v = j.get<double>(); }
void from_j(const json& j, int& v) { v = static_cast<int>(j.get<int64_t>()); }
void from_j(const json& j, uint32_t& v) { v = static_cast<uint32_t>(j.get<int64_t>()); }
void from_j(const json& j, bool& v) { v = j.get<bool>(); }
void from_j(const json& j, std::string& v) { v = j.get<std::string>(); }
void from_j(const json& j, glm::dvec3& v) {
  v = {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}
json to_j(const std::vector<double>& v) { return json(v); }
void from_j(const json& j, std::vector<double>& v) { v = j.get<std::vector<double>>(); }
json to_j(const std::vector<glm::dvec2>& v) {
  json a = json::array();
  for (const auto& p : v) a.push_back(json::array({p.x, p.y}));
  return a;
}
void from_j(const json& j, std::vector<glm::dvec2>& v) {
  v.clear();
  for (const json& p : j) v.push_back({p[0].get<double>(), p[1].get<double>()});
}

json to_j(const std::vector<glm::dvec3>& v) {
  json a = json::array();
  for (const auto& p : v) a.push_back(to_j(p));
  return a;
}
void from_j(const json& j, std::vector<glm::dvec3>& v) {
  v.clear();
  for (const json& p : j) v.push_back({p[0].get<double>(), p[1].get<double>(), p[2].get<double>()});
}

// ---- enum names --------------------------------------------------------------
template <class E, size_t N>
using Names = std::array<std::pair<E, const char*>, N>;

constexpr Names<Environment::Type, 2> kEnvTypes{{{Environment::Type::Exr, "exr"},
                                                 {Environment::Type::Sky, "sky"}}};
constexpr Names<Environment::Parameterization, 4> kParams{
    {{Environment::Parameterization::Cube, "cube"},
     {Environment::Parameterization::Sphere, "sphere"},
     {Environment::Parameterization::DualParaboloid, "dual-paraboloid"},
     {Environment::Parameterization::LatLong, "latlong"}}};
constexpr Names<Water::Model, 4> kModels{{{Water::Model::Sines, "sines"},
                                          {Water::Model::Gerstner, "gerstner"},
                                          {Water::Model::Fft, "fft"},
                                          {Water::Model::None, "none"}}};
constexpr Names<Water::Spectrum, 4> kSpectra{
    {{Water::Spectrum::Phillips, "phillips"},
     {Water::Spectrum::PiersonMoskowitz, "pierson-moskowitz"},
     {Water::Spectrum::Jonswap, "jonswap"},
     {Water::Spectrum::Tma, "tma"}}};
constexpr Names<Water::Spreading, 2> kSpreadings{
    {{Water::Spreading::Hasselmann, "hasselmann"},
     {Water::Spreading::DonelanBanner, "donelan-banner"}}};

constexpr Names<Techniques::Fresnel, 3> kFresnels{{{Techniques::Fresnel::Schlick, "schlick"},
                                                   {Techniques::Fresnel::Exact, "exact"},
                                                   {Techniques::Fresnel::Cg, "cg"}}};

constexpr Names<Techniques::Refraction, 3> kRefractions{{{Techniques::Refraction::Single, "single"},
                                                         {Techniques::Refraction::Double, "double"},
                                                         {Techniques::Refraction::Reference, "reference"}}};

constexpr Names<Techniques::CubeFaces, 3> kCubeFaces{{{Techniques::CubeFaces::Auto, "auto"},
                                                      {Techniques::CubeFaces::SixPasses, "six-passes"},
                                                      {Techniques::CubeFaces::Multiview, "multiview"}}};

constexpr Names<Object::Shape, 4> kShapes{{{Object::Shape::Sphere, "sphere"},
                                            {Object::Shape::Box, "box"},
                                            {Object::Shape::Plane, "plane"},
                                            {Object::Shape::Gltf, "gltf"}}};
constexpr Names<Material::Type, 5> kMaterialTypes{{{Material::Type::Opaque, "opaque"},
                                                   {Material::Type::Metal, "metal"},
                                                   {Material::Type::Mirror, "mirror"},
                                                   {Material::Type::Glass, "glass"},
                                                   {Material::Type::Transparent, "transparent"}}};
constexpr Names<Material::Metal, 6> kMetals{{{Material::Metal::Gold, "gold"},
                                             {Material::Metal::Silver, "silver"},
                                             {Material::Metal::Copper, "copper"},
                                             {Material::Metal::Iron, "iron"},
                                             {Material::Metal::Aluminum, "aluminum"},
                                             {Material::Metal::Custom, "custom"}}};
constexpr Names<Material::Blend, 2> kBlends{{{Material::Blend::Alpha, "alpha"}, {Material::Blend::Additive, "additive"}}};
constexpr Names<Material::AlphaMode, 3> kAlphaModes{{{Material::AlphaMode::Opaque, "opaque"},
                                                     {Material::AlphaMode::Mask, "mask"},
                                                     {Material::AlphaMode::Blend, "blend"}}};

template <class E, size_t N>
std::string name_of(const Names<E, N>& names, E e) {
  for (auto& [v, n] : names)
    if (v == e) return n;
  return "?";
}

// ---- rules -----------------------------------------------------------------
FieldRule number() { return {}; }
FieldRule num(std::optional<double> lo, bool lo_open, std::optional<double> hi, bool hi_open) {
  FieldRule r;
  r.lo = lo, r.hi = hi, r.lo_open = lo_open, r.hi_open = hi_open;
  return r;
}
FieldRule gt(double lo) { return num(lo, true, std::nullopt, false); }
FieldRule ge(double lo) { return num(lo, false, std::nullopt, false); }
FieldRule closed(double lo, double hi) { return num(lo, false, hi, false); }
FieldRule open(double lo, double hi) { return num(lo, true, hi, true); }
FieldRule left_open(double lo, double hi) { return num(lo, true, hi, false); }
FieldRule integer(double lo, double hi, bool pow2 = false) {
  FieldRule r = closed(lo, hi);
  r.type = FieldType::Integer;
  r.pow2 = pow2;
  return r;
}
FieldRule vec3(bool nonzero = false, bool normalize = false) {
  FieldRule r;
  r.type = FieldType::Vec3;
  r.nonzero = nonzero, r.normalize = normalize;
  return r;
}
FieldRule colour() {  // linear RGB, each channel in [0, 1]
  FieldRule r = closed(0, 1);
  r.type = FieldType::Vec3;
  return r;
}
FieldRule per_channel(double lo, double hi) {  // R, G, B, each in [lo, hi]
  FieldRule r = closed(lo, hi);
  r.type = FieldType::Vec3;
  return r;
}
FieldRule numbers(size_t min_len, size_t max_len, FieldRule element) {
  element.type = FieldType::Numbers;
  element.min_len = min_len, element.max_len = max_len;
  return element;
}
FieldRule complex_ior() { return {FieldType::ComplexIor}; }
FieldRule points(size_t min_len, size_t max_len, double lo, double hi) {
  FieldRule r = closed(lo, hi);
  r.type = FieldType::Points;
  r.min_len = min_len, r.max_len = max_len;
  return r;
}
FieldRule boolean() { return {FieldType::Bool}; }
FieldRule string() { return {FieldType::String}; }
template <class E, size_t N>
FieldRule choice(const Names<E, N>& names) {
  FieldRule r{FieldType::Enum};
  for (auto& [v, n] : names) r.choices.push_back(n);
  return r;
}

// ---- row builders ------------------------------------------------------------
template <class Sec, class T>
Field<Scene> row(std::string path, Sec Scene::*sec, T Sec::*mem, FieldRule rule, std::string doc) {
  bool norm = rule.normalize;
  return {std::move(path), std::move(rule), std::move(doc),
          [sec, mem](const Scene& s) { return to_j(s.*sec.*mem); },
          [sec, mem, norm](Scene& s, const json& j) {
            from_j(j, s.*sec.*mem);
            if constexpr (std::is_same_v<T, glm::dvec3>)
              if (norm) s.*sec.*mem = glm::normalize(s.*sec.*mem);
          }};
}

template <class Sec, class E, size_t N>
Field<Scene> enum_row(std::string path, Sec Scene::*sec, E Sec::*mem, const Names<E, N>& names,
                      std::string doc) {
  return {std::move(path), choice(names), std::move(doc),
          [sec, mem, &names](const Scene& s) { return json(name_of(names, s.*sec.*mem)); },
          [sec, mem, &names](Scene& s, const json& j) {
            for (auto& [v, n] : names)
              if (j.get<std::string>() == n) s.*sec.*mem = v;
          }};
}

// A field of a list entry (Wave, Object) at a member, or a member of a member
// (Object::material).
template <class Entry, class T>
Field<Entry> entry_row(std::string path, T Entry::*mem, FieldRule rule, std::string doc) {
  bool norm = rule.normalize;
  return {std::move(path), std::move(rule), std::move(doc), [mem](const Entry& e) { return to_j(e.*mem); },
          [mem, norm](Entry& e, const json& j) {
            from_j(j, e.*mem);
            if constexpr (std::is_same_v<T, glm::dvec3>)
              if (norm) e.*mem = glm::normalize(e.*mem);
          }};
}
template <class Entry, class E, size_t N>
Field<Entry> entry_enum(std::string path, E Entry::*mem, const Names<E, N>& names, std::string doc) {
  return {std::move(path), choice(names), std::move(doc),
          [mem, &names](const Entry& e) { return json(name_of(names, e.*mem)); },
          [mem, &names](Entry& e, const json& j) {
            for (auto& [v, n] : names)
              if (j.get<std::string>() == n) e.*mem = v;
          }};
}
template <class T>
Field<Object> material_row(std::string path, T Material::*mem, FieldRule rule, std::string doc) {
  return {"material." + path, std::move(rule), std::move(doc),
          [mem](const Object& o) { return to_j(o.material.*mem); },
          [mem](Object& o, const json& j) { from_j(j, o.material.*mem); }};
}
template <class E, size_t N>
Field<Object> material_enum(std::string path, E Material::*mem, const Names<E, N>& names, std::string doc) {
  return {"material." + path, choice(names), std::move(doc),
          [mem, &names](const Object& o) { return json(name_of(names, o.material.*mem)); },
          [mem, &names](Object& o, const json& j) {
            for (auto& [v, n] : names)
              if (j.get<std::string>() == n) o.material.*mem = v;
          }};
}

template <class T>
Field<Object> cube_map_row(std::string path, T CubeMap::*mem, FieldRule rule, std::string doc) {
  return {"cube_map." + path, std::move(rule), std::move(doc),
          [mem](const Object& o) { return to_j(o.cube_map.*mem); },
          [mem](Object& o, const json& j) { from_j(j, o.cube_map.*mem); }};
}

template <class T>
Field<Object> motion_row(std::string path, T Motion::*mem, FieldRule rule, std::string doc) {
  return {"motion." + path, std::move(rule), std::move(doc), [mem](const Object& o) { return to_j(o.motion.*mem); },
          [mem](Object& o, const json& j) { from_j(j, o.motion.*mem); }};
}

template <class T>
Field<Scene> ripples_row(std::string path, T Ripples::*mem, FieldRule rule, std::string doc) {
  return {"water.ripples." + path, std::move(rule), std::move(doc),
          [mem](const Scene& s) { return to_j(s.water.ripples.*mem); },
          [mem](Scene& s, const json& j) { from_j(j, s.water.ripples.*mem); }};
}

template <class Entry>
EntrySchema make_entry_schema(std::string noun, const std::vector<Field<Entry>>& fields) {
  EntrySchema out{std::move(noun), {}};
  const Entry def{};
  for (const auto& f : fields) out.fields.push_back({f.path, f.rule, f.doc, f.get(def)});
  return out;
}

// A list of entries (the JSON array at path), its entries' fields from
// `fields` (nested by their dotted paths), its size within [0, max].
template <class Entry>
Field<Scene> list_row(std::string path, std::function<const std::vector<Entry>&(const Scene&)> read,
                      std::function<std::vector<Entry>&(Scene&)> list, const std::vector<Field<Entry>>& fields,
                      const EntrySchema& schema, double max, std::string doc) {
  FieldRule r = integer(0, max);  // bounds apply to the entry count
  r.type = FieldType::List;
  r.entries = &schema;
  return {std::move(path), r, std::move(doc),
          [read, &fields](const Scene& s) {
            json a = json::array();
            for (const Entry& e : read(s)) {
              json o = json::object();
              for (auto& f : fields) detail::set_at(o, f.path, f.get(e));
              a.push_back(std::move(o));
            }
            return a;
          },
          [list, &fields](Scene& s, const json& j) {
            auto& out = list(s);
            out.clear();
            for (const json& e : j) {
              Entry entry;
              for (auto& f : fields)
                if (const json* v = detail::value_at(e, f.path)) f.set(entry, *v);
              out.push_back(std::move(entry));
            }
          }};
}


const EntrySchema& wave_schema() {
  static const EntrySchema s = make_entry_schema("wave", wave_fields());
  return s;
}
const EntrySchema& object_schema() {
  static const EntrySchema s = make_entry_schema("object", object_fields());
  return s;
}

std::vector<Field<Scene>> build_scene_fields() {
  using S = Scene;
  using C = Camera;
  using E = Environment;
  using W = Water;
  using R = Render;
  using T = Techniques;
  return {
      {"name", string(), "free-form scene name (shown in logs and sidecars)",
       [](const S& s) { return json(s.name); }, [](S& s, const json& j) { s.name = j; }},

      row("camera.position", &S::camera, &C::position, vec3(), "eye position (m)"),
      row("camera.target", &S::camera, &C::target, vec3(), "point looked at (m); != position"),
      row("camera.up", &S::camera, &C::up, vec3(true),
          "up hint; must not be parallel to the view direction"),
      row("camera.fov_y_deg", &S::camera, &C::fov_y_deg, open(0, 180), "vertical field of view (deg)"),
      row("camera.near", &S::camera, &C::near, gt(0), "near clip distance (m)"),
      row("camera.far", &S::camera, &C::far, gt(0), "far clip distance (m); > camera.near"),
      row("camera.gltf_object", &S::camera, &C::gltf_object, string(),
          "name of a gltf object whose model's first camera replaces this one; \"\" none"),

      enum_row("environment.type", &S::environment, &E::type, kEnvTypes,
               "exr: lat-long or cube image at environment.path; sky: analytic sky + sun"),
      row("environment.path", &S::environment, &E::path, string(),
          "EXR file: absolute, \"$assets/...\" (SNELL_ASSETS_DIR) or relative to the scene file"),
      row("environment.intensity", &S::environment, &E::intensity, ge(0),
          "scale on the environment radiance"),
      row("environment.sun_direction", &S::environment, &E::sun_direction, vec3(true, true),
          "direction toward the sun (normalised on load)"),
      row("environment.sun_intensity", &S::environment, &E::sun_intensity, ge(0),
          "scale on the sun radiance (sky model)"),
      row("environment.turbidity", &S::environment, &E::turbidity, closed(1, 10),
          "sky haze: 1 clear .. 10 hazy"),
      enum_row("environment.parameterization", &S::environment, &E::parameterization, kParams,
               "the map reflections sample: cube, sphere (the seed's (x, y, z + 1) map, centred on +Z), "
               "dual-paraboloid or latlong; the sky seen directly always uses the cube"),
      row("environment.map_kib", &S::environment, &E::map_kib, integer(0, 262144),
          "memory of the reflections' map (KiB, RGBA32F): a sphere, dual-paraboloid or latlong map, or "
          "the cube itself (six faces; the sky seen directly too); 0 = the cube's natural size"),
      row("environment.fog_density", &S::environment, &E::fog_density, closed(0, 10),
          "distance fog per metre: a surface at d keeps exp(-density d) of its light and gains the rest of the mean "
          "sky radiance; the sky is not fogged; 0 = none"),

      enum_row("water.model", &S::water, &W::model, kModels, "surface model"),
      list_row<Wave>("water.waves", [](const S& s) -> const std::vector<Wave>& { return s.water.waves; },
                     [](S& s) -> std::vector<Wave>& { return s.water.waves; }, wave_fields(), wave_schema(), 64,
               "sum-of-sines / Gerstner components, each {amplitude_m, wavelength_m, direction_deg, "
               "speed_mps, steepness} (see water.waves.N.*)"),
      row("water.height_m", &S::water, &W::height_m, number(), "mean water level y (m)"),
      enum_row("water.spectrum", &S::water, &W::spectrum, kSpectra, "fft: wave spectrum"),
      row("water.wind_speed", &S::water, &W::wind_speed, closed(0, 100),
          "fft: wind speed U10 at 10 m (m/s)"),
      row("water.wind_direction_deg", &S::water, &W::wind_direction_deg, closed(-360, 360),
          "fft: wind direction (deg, 0 = +Z, 90 = +X)"),
      row("water.fetch_km", &S::water, &W::fetch_km, left_open(0, 1e6),
          "fft: fetch for JONSWAP/TMA (km)"),
      row("water.depth_m", &S::water, &W::depth_m, gt(0), "fft: water depth for TMA / dispersion (m)"),
      enum_row("water.spreading", &S::water, &W::spreading, kSpreadings,
               "fft: directional spreading function"),
      row("water.swell", &S::water, &W::swell, closed(0, 1), "fft: swell amount 0..1"),
      row("water.gamma", &S::water, &W::gamma, closed(1, 10), "fft: JONSWAP peak enhancement"),
      row("water.patch_m", &S::water, &W::patch_m, gt(0), "fft: tile size of the first cascade (m)"),
      row("water.resolution", &S::water, &W::resolution, integer(16, 4096, true),
          "fft: grid size per cascade"),
      row("water.choppiness", &S::water, &W::choppiness, closed(0, 10),
          "fft: horizontal displacement scale"),
      row("water.seed", &S::water, &W::seed, integer(0, 4294967295.0), "fft: random seed"),
      row("water.cascades", &S::water, &W::cascades, integer(1, 4), "fft: number of cascades"),
      row("water.grid_spacing_px", &S::water, &W::grid_spacing_px, closed(1, 64),
          "projected grid: about this many pixels between neighbouring vertices on screen"),
      row("water.enabled", &S::water, &W::enabled, boolean(), "draw the water surface"),
      row("water.reflection.enabled", &S::water, &W::reflection_enabled, boolean(),
          "reflect the objects in the water (a planar reflection, drawn only when the scene has objects)"),
      row("water.reflection.resolution", &S::water, &W::reflection_resolution, closed(0.125, 1),
          "planar reflection: its target's size as a fraction of the frame's"),
      row("water.reflection.ripple", &S::water, &W::reflection_ripple, closed(0, 1),
          "planar reflection: lookup offset (fraction of the screen) per unit of surface slope"),
      row("water.refraction.enabled", &S::water, &W::refraction_enabled, boolean(),
          "show the objects under the water through it (a refraction target, drawn only when an object "
          "reaches below the water level)"),
      row("water.refraction.resolution", &S::water, &W::refraction_resolution, closed(0.125, 1),
          "refraction: its target's size as a fraction of the frame's"),
      row("water.refraction.ripple", &S::water, &W::refraction_ripple, closed(0, 1),
          "refraction: lookup offset (fraction of the screen) per unit of surface slope"),
      row("water.absorption", &S::water, &W::absorption, per_channel(0, 100),
          "Beer-Lambert absorption per metre of water for R, G, B (default: pure water, Pope & Fry 1997)"),
      row("water.foam.enabled", &S::water, &W::foam_enabled, boolean(),
          "foam where the surface folds (the FFT ocean's and Gerstner waves' Jacobian; sines have none)"),
      row("water.foam.jacobian", &S::water, &W::foam_jacobian, closed(-1, 2),
          "foam starts where the Jacobian J falls below this, and covers fully 0.1 below it"),
      row("water.foam.albedo", &S::water, &W::foam_albedo, closed(0, 1), "foam's diffuse albedo"),
      ripples_row("enabled", &Ripples::enabled, boolean(),
                  "interactive ripples: a damped wave equation on a grid around the camera, stable at any time "
                  "step (ADI), forced by the objects that move (objects.N.motion) where they cross the water "
                  "level, added to the other waves"),
      ripples_row("resolution", &Ripples::resolution, integer(32, 1024, true), "ripples: cells a side"),
      ripples_row("size_m", &Ripples::size_m, closed(1, 1e4), "ripples: side of the grid (m)"),
      ripples_row("damping", &Ripples::damping, closed(0, 100),
                  "ripples: 1/s; amplitude decays as exp(-damping t / 2)"),
      ripples_row("speed_mps", &Ripples::speed_mps, closed(0.01, 100), "ripples: wave speed (m/s)"),
      ripples_row("strength", &Ripples::strength, closed(0, 1),
                  "ripples: a moving object's dip in the water, as a fraction of its draft"),
      ripples_row("time_step_s", &Ripples::time_step_s, closed(1e-4, 1),
                  "ripples: the longest step; a frame takes as many as it needs, at most 4 (longer ones are "
                  "stable, only less accurate)"),
      ripples_row("warmup_s", &Ripples::warmup_s, closed(0, 600),
                  "ripples: the first frame starts from still water this long before its time (up to 16 steps)"),

      enum_row("techniques.fresnel", &S::techniques, &T::fresnel, kFresnels,
               "reflectance of the water from above and of glass from outside: schlick, exact (Fresnel "
               "equations) or cg (clamp(bias + scale (1 - cos)^power), The Cg Tutorial 7.4); from below or "
               "inside always exact; metals: Schlick's form (schlick, cg) or exact"),
      row("techniques.cg.bias", &S::techniques, &T::cg_bias, closed(-1, 1), "cg Fresnel: bias"),
      row("techniques.cg.scale", &S::techniques, &T::cg_scale, closed(0, 10), "cg Fresnel: scale"),
      row("techniques.cg.power", &S::techniques, &T::cg_power, closed(0.1, 20), "cg Fresnel: power"),
      enum_row("techniques.refraction", &S::techniques, &T::refraction, kRefractions,
               "glass: single (refract once at the front face, look the environment up), double (Wyman 2005: and "
               "again at the back face, found in image space) or reference (the double-precision CPU ray tracer: "
               "analytic glass, mirrors and smooth metals in an environment, no water)"),
      row("techniques.reference.samples", &S::techniques, &T::reference_samples, integer(1, 8),
          "reference: samples per pixel side (n x n per pixel, box filter)"),
      row("techniques.screen_refraction", &S::techniques, &T::screen_refraction, boolean(),
          "glass also refracts the objects and water drawn behind it, followed in screen space with depth "
          "rejection (single-sample frames); false: the environment (or its cube map) only"),
      row("techniques.screen_refraction_steps", &S::techniques, &T::screen_refraction_steps, integer(1, 16),
          "screen refraction: fixed-point steps along each refracted ray (snell report's screen-refraction family)"),
      row("techniques.planar_mirrors", &S::techniques, &T::planar_mirrors, boolean(),
          "plane-shaped mirrors reflect the other objects through a mirrored view drawn inside the mirror's "
          "outline (the stencil method); false: the environment (or its cube map) only"),
      enum_row("techniques.cube_faces", &S::techniques, &T::cube_faces, kCubeFaces,
               "dynamic cube maps' faces: auto (one multiview pass where the device passes a start-up self-test "
               "and the faces hold only objects and sky, else six passes), six-passes, or multiview (forced where "
               "the faces allow it, even on a device that fails the self-test)"),

      row("render.width", &S::render, &R::width, integer(1, 16384), "image width (px)"),
      row("render.height", &S::render, &R::height, integer(1, 16384), "image height (px)"),
      row("render.exposure", &S::render, &R::exposure, gt(0), "linear exposure multiplier"),
      row("render.msaa", &S::render, &R::msaa, integer(1, 4, true),
          "samples per pixel for the scene's geometry, resolved before capture; 1 or 4 (2 where the device has it)"),

      list_row<Object>("objects", [](const S& s) -> const std::vector<Object>& { return s.objects; },
                       [](S& s) -> std::vector<Object>& { return s.objects; }, object_fields(), object_schema(), 256,
               "objects over the water, each {name, shape, ..., material: {...}} (see objects.N.*)"),
  };
}

std::vector<Field<Wave>> build_wave_fields() {
  using W = Wave;
  return {
      entry_row("amplitude_m", &W::amplitude_m, ge(0), "crest height above mean (m)"),
      entry_row("wavelength_m", &W::wavelength_m, gt(0), "crest-to-crest distance (m)"),
      entry_row("direction_deg", &W::direction_deg, closed(-360, 360), "travel direction (deg, 0 = +Z, 90 = +X)"),
      entry_row("speed_mps", &W::speed_mps, ge(0), "phase speed (m/s); 0 = deep-water dispersion"),
      entry_row("steepness", &W::steepness, closed(0, 1), "Gerstner Q (0 = sine, 1 = sharpest)"),
  };
}

std::vector<Field<Object>> build_object_fields() {
  using O = Object;
  using M = Material;
  return {
      entry_row("name", &O::name, string(), "free-form; unique within the scene when given"),
      entry_enum("shape", &O::shape, kShapes, "sphere (radius), box (size [x, y, z]), plane (size [x, z], facing +Y), "
                                              "gltf (path, scale)"),
      entry_row("radius", &O::radius, gt(0), "sphere radius (m)"),
      entry_row("size", &O::size, numbers(2, 3, gt(0)),
                "box [x, y, z] or plane [x, z]: full side lengths (m); absent = 1 m each"),
      entry_row("path", &O::path, string(),
                "gltf: .gltf or .glb file, absolute, \"$assets/...\" or relative to the scene file"),
      entry_row("scale", &O::scale, gt(0), "gltf: uniform scale"),
      entry_row("position", &O::position, vec3(), "centre (m)"),
      entry_row("rotation_deg", &O::rotation_deg, vec3(),
                "rotations about the world x, then y, then z axis (deg; right-handed, counter-clockwise seen "
                "from the axis' positive end)"),
      material_enum("type", &M::type, kMaterialTypes, "opaque, metal, mirror, glass or transparent"),
      material_row("base_color", &M::base_color, colour(), "linear RGB albedo (opaque) or tint (transparent)"),
      material_row("roughness", &M::roughness, closed(0, 1),
                   "GGX perceptual roughness; glass and mirror: 0 (sharp) unless given, else the prefiltered "
                   "environment at its level (frosted glass, a brushed mirror)"),
      material_row("metallic", &M::metallic, closed(0, 1), "opaque: 0 dielectric .. 1 metal (glTF metal-rough)"),
      material_enum("metal", &M::metal, kMetals,
                    "metal: published complex IOR per channel (gold, silver, copper: Johnson & Christy 1972; iron: "
                    "1974; aluminum: Rakic 1995) or custom (ior_complex)"),
      material_row("ior_complex", &M::ior_complex, complex_ior(), "metal custom: [[n, k], [n, k], [n, k]] for R, G, B"),
      material_row("ior", &M::ior, closed(1, 4), "glass: index of refraction"),
      material_row("dispersion", &M::dispersion, closed(0, 10), "glass: 20 / Abbe number (KHR_materials_dispersion)"),
      material_row("transmission", &M::transmission, closed(0, 1), "glass: transmitted fraction"),
      material_row("thickness", &M::thickness, ge(0), "glass: m; 0 = thin-walled"),
      material_row("attenuation_color", &M::attenuation_color, colour(),
                   "glass: colour after attenuation_distance (KHR_materials_volume)"),
      material_row("attenuation_distance", &M::attenuation_distance, ge(0), "glass: m; 0 = no absorption"),
      material_row("alpha", &M::alpha, closed(0, 1), "transparent: opacity"),
      material_enum("blend", &M::blend, kBlends, "transparent: alpha (over) or additive"),
      material_enum("alpha_mode", &M::alpha_mode, kAlphaModes,
                    "transparent: opaque (alpha ignored), mask (alpha test at alpha_cutoff) or blend"),
      material_row("alpha_cutoff", &M::alpha_cutoff, closed(0, 1), "transparent, mask: alpha below it is cut"),
      material_row("alpha_to_coverage", &M::alpha_to_coverage, boolean(),
                   "transparent, mask: alpha as MSAA coverage (needs render.msaa = 4)"),
      material_row("texture", &M::texture, string(),
                   "\"\" none, \"checker\", or an image file (resolved like environment.path)"),
      material_row("texture_scale", &M::texture_scale, closed(0.001, 1e4), "checker: squares across the [0, 1] texture range"),
      cube_map_row("update", &CubeMap::update, string(),
                   "a cube map of the scene without this object, rendered from its centre, which it reflects (and "
                   "glass refracts) instead of the environment (metal, mirror, glass): \"none\" (the environment), "
                   "\"every-frame\", \"faces-per-frame:K\" (K of the six faces each frame, round robin, K in 1..6; "
                   "all six on the first frame) or \"once\" (the first frame only, for a static scene)"),
      cube_map_row("resolution", &CubeMap::resolution, integer(8, 2048), "cube map: texels per face side"),
      motion_row("velocity", &Motion::velocity, per_channel(-1e3, 1e3),
                 "m/s: the object moves by velocity x t from its position (translation only)"),
      motion_row("path", &Motion::path, points(2, 64, -1e5, 1e5),
                 "[] or 2..64 [x, y, z] offsets from position: the object goes round this closed polyline"),
      motion_row("speed_mps", &Motion::speed_mps, left_open(0, 1e3), "m/s along motion.path"),
  };
}
} // namespace

std::vector<Wave> default_waves() {
  // A calm-sea set: long swell plus shorter wind waves at spread directions.
  // Amplitude/wavelength ratios stay well under the breaking limit (~1/7).
  return {
      {0.45, 42.0, 0.0, 0.0, 0.30},  {0.28, 23.0, 27.0, 0.0, 0.35},
      {0.16, 13.0, -33.0, 0.0, 0.40}, {0.08, 6.5, 58.0, 0.0, 0.45},
      {0.04, 3.3, -71.0, 0.0, 0.45},  {0.02, 1.7, 12.0, 0.0, 0.50},
  };
}

const std::vector<Field<Scene>>& scene_fields() {
  static const std::vector<Field<Scene>> fields = build_scene_fields();
  return fields;
}

const std::vector<Field<Wave>>& wave_fields() {
  static const std::vector<Field<Wave>> fields = build_wave_fields();
  return fields;
}

const std::vector<Field<Object>>& object_fields() {
  static const std::vector<Field<Object>> fields = build_object_fields();
  return fields;
}

const EntryField* EntrySchema::find(const std::string& path) const {
  for (auto& f : fields)
    if (f.path == path) return &f;
  return nullptr;
}

bool EntrySchema::is_section(const std::string& path) const {
  for (auto& f : fields)
    if (f.path.size() > path.size() && f.path.compare(0, path.size(), path) == 0 && f.path[path.size()] == '.')
      return true;
  return false;
}

std::vector<std::string> EntrySchema::known() const {
  std::vector<std::string> out;
  for (auto& f : fields) {
    out.push_back(f.path);
    const size_t dot = f.path.rfind('.');
    if (dot != std::string::npos && std::find(out.begin(), out.end(), f.path.substr(0, dot)) == out.end())
      out.push_back(f.path.substr(0, dot));
  }
  return out;
}

const Field<Scene>* find_list_field_prefix(const std::string& key) {
  for (auto& f : scene_fields())
    if (f.rule.type == FieldType::List && key.size() > f.path.size() && key.compare(0, f.path.size(), f.path) == 0 &&
        key[f.path.size()] == '.')
      return &f;
  return nullptr;
}

const Field<Scene>* find_scene_field(const std::string& path) {
  for (auto& f : scene_fields())
    if (f.path == path) return &f;
  return nullptr;
}

std::string to_string(Environment::Type e) { return name_of(kEnvTypes, e); }
std::string to_string(Environment::Parameterization e) { return name_of(kParams, e); }
std::string to_string(Water::Model e) { return name_of(kModels, e); }
std::string to_string(Water::Spectrum e) { return name_of(kSpectra, e); }
std::string to_string(Water::Spreading e) { return name_of(kSpreadings, e); }
std::string to_string(Techniques::Fresnel e) { return name_of(kFresnels, e); }
std::string to_string(Techniques::Refraction e) { return name_of(kRefractions, e); }
std::string to_string(Object::Shape e) { return name_of(kShapes, e); }
std::string to_string(Material::Type e) { return name_of(kMaterialTypes, e); }
std::string to_string(Material::Metal e) { return name_of(kMetals, e); }

} // namespace snell::scene
