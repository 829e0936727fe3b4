// The scene schema table: every field of a scene file, in one place.
// Defaults are not repeated here: they come from the struct initialisers in
// scene.hpp (the table reads them through each row's getter from Scene{}).
#include "engine/scene/scene_schema.hpp"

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
constexpr Names<Water::Model, 3> kModels{{{Water::Model::Sines, "sines"},
                                          {Water::Model::Gerstner, "gerstner"},
                                          {Water::Model::Fft, "fft"}}};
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

template <class T>
Field<Wave> wave_row(std::string name, T Wave::*mem, FieldRule rule, std::string doc) {
  return {std::move(name), std::move(rule), std::move(doc),
          [mem](const Wave& w) { return to_j(w.*mem); },
          [mem](Wave& w, const json& j) { from_j(j, w.*mem); }};
}

Field<Scene> waves_row() {
  FieldRule r = integer(0, 64);  // bounds apply to the entry count
  r.type = FieldType::WaveList;
  return {"water.waves", r,
          "sum-of-sines / Gerstner components, each {amplitude_m, wavelength_m, direction_deg, "
          "speed_mps, steepness} (see water.waves.N.*)",
          [](const Scene& s) {
            json a = json::array();
            for (const Wave& w : s.water.waves) {
              json o = json::object();
              for (auto& f : wave_fields()) o[f.path] = f.get(w);
              a.push_back(std::move(o));
            }
            return a;
          },
          [](Scene& s, const json& j) {
            s.water.waves.clear();
            for (const json& e : j) {
              Wave w;
              for (auto& [k, v] : e.items())
                if (auto* f = find_wave_field(k)) f->set(w, v);
              s.water.waves.push_back(w);
            }
          }};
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
          "memory of a sphere, dual-paraboloid or latlong map (KiB, RGBA32F); 0 = the cube's"),

      enum_row("water.model", &S::water, &W::model, kModels, "surface model"),
      waves_row(),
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

      enum_row("techniques.fresnel", &S::techniques, &T::fresnel, kFresnels,
               "water reflectance from above: schlick, exact (Fresnel equations) or cg "
               "(clamp(bias + scale (1 - cos)^power), The Cg Tutorial 7.4); from below always exact"),
      row("techniques.cg.bias", &S::techniques, &T::cg_bias, closed(-1, 1), "cg Fresnel: bias"),
      row("techniques.cg.scale", &S::techniques, &T::cg_scale, closed(0, 10), "cg Fresnel: scale"),
      row("techniques.cg.power", &S::techniques, &T::cg_power, closed(0.1, 20), "cg Fresnel: power"),

      row("render.width", &S::render, &R::width, integer(1, 16384), "image width (px)"),
      row("render.height", &S::render, &R::height, integer(1, 16384), "image height (px)"),
      row("render.exposure", &S::render, &R::exposure, gt(0), "linear exposure multiplier"),
      row("render.msaa", &S::render, &R::msaa, integer(1, 4, true),
          "samples per pixel for the scene's geometry, resolved before capture; 1 or 4 (2 where the device has it)"),
  };
}

std::vector<Field<Wave>> build_wave_fields() {
  return {
      wave_row("amplitude_m", &Wave::amplitude_m, ge(0), "crest height above mean (m)"),
      wave_row("wavelength_m", &Wave::wavelength_m, gt(0), "crest-to-crest distance (m)"),
      wave_row("direction_deg", &Wave::direction_deg, closed(-360, 360),
               "travel direction (deg, 0 = +Z, 90 = +X)"),
      wave_row("speed_mps", &Wave::speed_mps, ge(0), "phase speed (m/s); 0 = deep-water dispersion"),
      wave_row("steepness", &Wave::steepness, closed(0, 1), "Gerstner Q (0 = sine, 1 = sharpest)"),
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

const Field<Scene>* find_scene_field(const std::string& path) {
  for (auto& f : scene_fields())
    if (f.path == path) return &f;
  return nullptr;
}

const Field<Wave>* find_wave_field(const std::string& name) {
  for (auto& f : wave_fields())
    if (f.path == name) return &f;
  return nullptr;
}

std::string to_string(Environment::Type e) { return name_of(kEnvTypes, e); }
std::string to_string(Environment::Parameterization e) { return name_of(kParams, e); }
std::string to_string(Water::Model e) { return name_of(kModels, e); }
std::string to_string(Water::Spectrum e) { return name_of(kSpectra, e); }
std::string to_string(Water::Spreading e) { return name_of(kSpreadings, e); }
std::string to_string(Techniques::Fresnel e) { return name_of(kFresnels, e); }

} // namespace snell::scene
