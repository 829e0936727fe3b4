#pragma once
// snell::scene: the typed scene a JSON scene file describes, and the loader API.
// Every field (path, type, default, range, doc) is listed once, in the schema
// table of scene_schema.cpp; the parser, validator, --set overrides,
// scene_to_json and scene_fields_help() are all driven by that table.
// Units: metres, seconds, degrees; right-handed, +Y up.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

namespace snell::scene {

struct Camera {
  glm::dvec3 position{0, 3, -10};
  glm::dvec3 target{0, 0, 0};
  glm::dvec3 up{0, 1, 0};
  double fov_y_deg = 60;  // vertical field of view
  double near = 0.1;
  double far = 5000;
  // The name of a gltf object whose model's first camera replaces this one
  // (position, target, up, field of view, near and far); "" none.
  std::string gltf_object;
};

struct Environment {
  enum class Type { Exr, Sky } type = Type::Sky;
  // Resolved on load: absolute stays, "$assets/..." is joined to assets_dir(),
  // anything else is relative to the scene file's directory. Existence is not
  // checked here (the image loader names a missing file). Empty = none given.
  std::string path;
  double intensity = 1.0;  // scale on the environment radiance
  // Unit vector pointing TOWARD the sun: elevation 20 deg, in front of the
  // default camera (which looks along +Z).
  glm::dvec3 sun_direction{0.0, 0.3420201433256687, 0.9396926207859084};
  double sun_intensity = 1.0;  // scale on the sky model's sun radiance
  double turbidity = 3;        // sky model haze, 1 (clear) .. 10 (hazy)
  // The map reflections sample (the sky seen directly always uses the cube),
  // built from the same source at map_kib KiB (0: the cube's own size).
  enum class Parameterization { Cube, Sphere, DualParaboloid, LatLong } parameterization = Parameterization::Cube;
  int map_kib = 0;
  // Distance fog: what is drawn at distance d keeps exp(-fog_density d) of
  // its light and gains the rest of the mean sky radiance (the light the fog
  // scatters toward the eye); the sky itself is not fogged. Shaded in the
  // camera's own passes (object.frag, water_surface.frag: kFog); 0: none.
  double fog_density = 0;  // per metre
};

struct Wave {
  double amplitude_m = 0.5;
  double wavelength_m = 10;
  double direction_deg = 0;  // travel direction, 0 = +Z, 90 = +X
  double speed_mps = 0;      // 0 = from deep-water dispersion sqrt(g*L/(2*pi))
  double steepness = 0.5;    // Gerstner Q in [0,1]
};

// The default sum-of-sines wave set (also what an absent "water.waves" means).
std::vector<Wave> default_waves();

// Interactive ripples (engine/render/ripples.hpp, water/ripples.hpp): a
// damped wave equation on a square grid around the camera, forced by the
// objects that move (objects.N.motion) where they cross the mean water
// plane, added to the water's other waves.
struct Ripples {
  bool enabled = false;
  int resolution = 256;        // cells a side
  double size_m = 64;          // side of the grid
  double damping = 0.2;        // 1/s: amplitude decays as exp(-damping t / 2)
  double speed_mps = 2.0;      // wave speed c
  double strength = 0.25;      // a moving object's dip: strength x its draft (at most its waterline radius)
  double time_step_s = 1.0 / 30;  // the longest step (a frame takes as many as it needs, up to 4)
  double warmup_s = 4.0;       // the first frame starts from still water this long before its time
};

struct Water {
  // none: no water (the same as enabled = false, which loading sets).
  enum class Model { Sines, Gerstner, Fft, None } model = Model::Sines;
  std::vector<Wave> waves = default_waves();
  double height_m = 0;  // mean water level (y)
  enum class Spectrum { Phillips, PiersonMoskowitz, Jonswap, Tma } spectrum = Spectrum::Jonswap;
  double wind_speed = 10;  // U10 in m/s
  double wind_direction_deg = 0;
  double fetch_km = 100;
  double depth_m = 1000;
  enum class Spreading { Hasselmann, DonelanBanner } spreading = Spreading::Hasselmann;
  double swell = 0;  // 0..1
  double gamma = 3.3;  // JONSWAP peak enhancement
  double patch_m = 256;
  int resolution = 256;  // FFT grid, power of two
  double choppiness = 1.0;
  uint32_t seed = 1;
  int cascades = 1;
  double grid_spacing_px = 8;  // projected grid: pixels between neighbouring vertices on screen
  bool enabled = true;
  // The planar reflection of the objects in the mean water plane (the
  // composite's local.rgb, local.a): only drawn when the scene has objects.
  bool reflection_enabled = true;
  double reflection_resolution = 0.5;  // its target's size as a fraction of the frame's
  double reflection_ripple = 0.03;     // lookup offset (fraction of the screen) per unit of surface slope
  // The refraction of the objects below the mean water plane (the
  // composite's refr): only drawn when an object reaches below it.
  bool refraction_enabled = true;
  double refraction_resolution = 0.5;
  double refraction_ripple = 0.03;
  // Beer-Lambert absorption per metre of water for R, G, B: pure water at
  // 650, 550 and 450 nm (Pope & Fry 1997, Applied Optics 36(33)).
  glm::dvec3 absorption{0.340, 0.0565, 0.00922};
  // Foam where the surface folds: the Jacobian J of the displacement (the FFT
  // ocean's and Gerstner waves'; 1 for sums of sines) below `foam_jacobian`,
  // fully foamed 0.1 below it, shaded as a diffuse white of `foam_albedo`.
  bool foam_enabled = true;
  double foam_jacobian = 0.72;
  double foam_albedo = 0.8;
  Ripples ripples;
};

// What an object is made of (the glass and transparency fields are parsed and
// validated here; the passes that use them say so in their files).
struct Material {
  enum class Type { Opaque, Metal, Mirror, Glass, Transparent } type = Type::Opaque;
  glm::dvec3 base_color{0.8, 0.8, 0.8};  // linear RGB albedo (opaque), tint (transparent)
  double roughness = 0.5;                 // GGX perceptual roughness (alpha = roughness^2)
  double metallic = 0.0;                  // opaque: metal-rough blend, 0 dielectric .. 1 metal
  // metal: which published complex IOR (and the seed's R0 for Schlick);
  // custom: ior_complex gives [n, k] for R, G, B.
  enum class Metal { Gold, Silver, Copper, Iron, Aluminum, Custom } metal = Metal::Gold;
  std::vector<glm::dvec2> ior_complex;    // empty, or 3 x [n, k]
  double ior = 1.5;                       // glass
  double dispersion = 0.0;                // glass: KHR_materials_dispersion, 20 / Abbe number
  double transmission = 1.0;              // glass
  double thickness = 0.0;                 // glass: thin-walled when 0 (m)
  glm::dvec3 attenuation_color{1, 1, 1};  // glass (KHR_materials_volume)
  double attenuation_distance = 0.0;      // glass: m; 0 = no absorption
  double alpha = 1.0;                     // transparent: coverage / opacity
  enum class Blend { Alpha, Additive } blend = Blend::Alpha;
  enum class AlphaMode { Opaque, Mask, Blend } alpha_mode = AlphaMode::Blend;
  double alpha_cutoff = 0.5;              // alpha_mode mask
  bool alpha_to_coverage = false;         // mask through MSAA coverage (render.msaa = 4)
  // "" none, "checker", or an image path (resolved like environment.path).
  std::string texture;
  double texture_scale = 8.0;             // checker: squares across the texture's [0, 1] range
};

// A cube map rendered on the fly from the object's centre: the scene without
// the object (sky, water, the other objects), which the object then reflects,
// and glass refracts, instead of the environment (metal, mirror and glass).
struct CubeMap {
  std::string update = "none";  // none, every-frame, faces-per-frame:K (K in 1..6), once (engine/scene/cube_update.hpp)
  int resolution = 128;         // texels per face side
  bool enabled() const { return update != "none"; }
};

// How an object moves (translation only): its offset from `position` at
// time t is velocity t plus the point at arc length speed_mps t along the
// closed polyline `path` (offsets from `position`, looped; empty: none).
struct Motion {
  glm::dvec3 velocity{0, 0, 0};    // m/s
  std::vector<glm::dvec3> path;    // m, 2..64 points, or empty
  double speed_mps = 1.0;          // along the path
  bool moves() const { return velocity != glm::dvec3(0) || !path.empty(); }
};

struct Object {
  std::string name;
  enum class Shape { Sphere, Box, Plane, Gltf } shape = Shape::Sphere;
  double radius = 0.5;                 // sphere (m)
  std::vector<double> size;            // box [x, y, z], plane [x, z]: full side lengths (m); empty = 1 m
  std::string path;                    // gltf: .gltf or .glb, resolved like environment.path
  double scale = 1.0;                  // gltf: uniform scale
  glm::dvec3 position{0, 0, 0};        // m
  glm::dvec3 rotation_deg{0, 0, 0};    // about the world axes: x, then y, then z (right-handed)
  Material material;
  CubeMap cube_map;
  Motion motion;
};

// How the renderer approximates what it cannot afford exactly.
struct Techniques {
  // Fresnel reflectance of the water seen from above and of glass seen from
  // outside: Schlick's approximation,
  // the exact unpolarised Fresnel equations, or the Cg Tutorial's empirical
  // clamp(bias + scale (1 - cos)^power). Seen from below it is always exact:
  // neither approximation has total internal reflection.
  enum class Fresnel { Schlick, Exact, Cg } fresnel = Fresnel::Schlick;
  double cg_bias = 0.02;  // the defaults make cg equal to Schlick for F0 = 0.02
  double cg_scale = 0.98;
  double cg_power = 5.0;
  // How glass refracts: single (refract once at the front face and look the
  // environment up), double (Wyman 2005: refract again at the back face found
  // in image space) or reference (the CPU ray tracer in double precision,
  // engine/trace, for scenes of analytic shapes in an environment).
  enum class Refraction { Single, Double, Reference } refraction = Refraction::Single;
  int reference_samples = 3;  // reference: samples per pixel side (a box filter over n x n)
  // Glass refracts what is drawn behind it (the other objects, the water) as
  // well as the environment: the refracted ray is followed in screen space
  // through a copy of the frame before the glass, rejecting what lies in
  // front of the glass (passes/glass_backdrop_pass.hpp). Single-sample
  // frames with glass and something else to see only.
  bool screen_refraction = true;
  int screen_refraction_steps = 3;  // fixed-point steps along each refracted ray (the report's error against steps)
  // A sharp mirror whose shape is a plane reflects the other objects through
  // a view from the camera mirrored in its plane, drawn only inside the
  // mirror's outline (the seed's stencil method; ObjectsModule::
  // add_mirror_views); false: the environment (or its cube map) only, as
  // other mirrors.
  bool planar_mirrors = true;
  // How a dynamic cube map renders its six faces: auto (in one multiview
  // pass where the device passes a start-up self-test and the faces hold
  // only objects and sky; six passes otherwise), six-passes, or multiview
  // (forced where it can be, even on a device that fails the self-test: for
  // tests and measurement). engine/render/cube_multiview.hpp.
  enum class CubeFaces { Auto, SixPasses, Multiview } cube_faces = CubeFaces::Auto;
};

struct Render {
  int width = 1280;
  int height = 720;
  double exposure = 1.0;
  int msaa = 1;  // samples per pixel for the scene's geometry (water): 1 or 4, resolved before capture
};

struct Scene {
  std::string name;
  Camera camera;
  Environment environment;
  Water water;
  Techniques techniques;
  Render render;
  std::vector<Object> objects;
  std::filesystem::path source;  // the scene file (empty for load_scene_json)
};

// Loads and validates a scene file. overrides: "key.path=value" (as --set),
// applied in order to the JSON before validation. Throws snell::Error
// (BadInput) naming the file, field and value.
Scene load_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

// Same from the file's text (what the fuzzer drives: tests/fuzz/).
Scene load_scene_text(const std::string& text, const std::string& origin,
                      const std::vector<std::string>& overrides = {}, const std::filesystem::path& base_dir = {});

// Same from an already-parsed document. origin names it in messages; relative
// environment.path values resolve against base_dir (empty = current directory).
Scene load_scene_json(const nlohmann::json& j, const std::string& origin,
                      const std::vector<std::string>& overrides = {},
                      const std::filesystem::path& base_dir = {});

// Full JSON of a scene, every field present (defaults filled in).
// load_scene_json(scene_to_json(s), ...) reproduces s.
nlohmann::json scene_to_json(const Scene& s);

// Plain-text table of every field: path, type, default, range, doc.
std::string scene_fields_help();
// The same as a Markdown table (for the README).
std::string scene_fields_markdown();

// Env var SNELL_ASSETS_DIR if set and non-empty, else the compile-time default.
std::filesystem::path assets_dir();

// Names for the enums, as used in JSON ("sines", "pierson-moskowitz", ...).
std::string to_string(Environment::Type);
std::string to_string(Environment::Parameterization);
std::string to_string(Water::Model);
std::string to_string(Water::Spectrum);
std::string to_string(Water::Spreading);
std::string to_string(Techniques::Fresnel);
std::string to_string(Techniques::Refraction);
std::string to_string(Object::Shape);
std::string to_string(Material::Type);
std::string to_string(Material::Metal);

} // namespace snell::scene
