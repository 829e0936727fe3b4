#pragma once
// snell report: each approximation's error against its run time, one family
// of settings at a time, measured in one run on the device at hand. A family
// measures each setting's error against a reference computed in double
// precision on the CPU (or by the reference tracer), never another
// approximation, unless the definition says otherwise (a resolution
// against the full one), and says which in `reference`.
#include "engine/image/float_image.hpp"
#include "engine/scene/scene.hpp"
#include "engine/vk/context.hpp"
#include "water/ocean_params.hpp"

#include <functional>

#include <glm/vec3.hpp>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace snell::app::report {

struct Row {
  std::string family, setting;
  double error = 0;
  std::string error_metric;  // what `error` is
  std::string reference;     // what it is measured against
  double ms = 0;             // the setting's cost, per `timing`
  std::string timing;        // how ms was measured
  // A stiff or extreme case: the parameter the error is plotted against
  // (time, wind, depth) instead of ms; x_label empty for the others.
  double x = 0;
  std::string x_label;
  // A stiff case's curve the row is a point of (a method at one steepness,
  // one edge): its plot then draws one line per series, in the order they
  // first appear, instead of labelling every point. Empty: a labelled point.
  std::string series;
  bool is_default = false;   // the setting a scene gets by default
  bool pareto = false;       // no other row of the family is both cheaper and nearer (report_pareto.hpp)
  nlohmann::json extra = nlohmann::json::object();  // the family's other figures (mean error, max, ...)
};

struct Context {
  const vk::Context& device;
  bool quick = false;
  std::function<void(const std::string&)> progress;  // one line to stderr
};

struct Family {
  std::string name;
  std::string summary;  // one line for --help and report.md
  std::function<std::vector<Row>(Context&)> run;
};

// Every family, in the report's order.
const std::vector<Family>& families();

// Families, one file each.
std::vector<Row> fresnel_family(Context& c);
std::vector<Row> refraction_family(Context& c);
std::vector<Row> screen_refraction_family(Context& c);
std::vector<Row> planar_reflection_family(Context& c);
std::vector<Row> cube_map_family(Context& c);
std::vector<Row> fft_family(Context& c);
std::vector<Row> environment_family(Context& c);
std::vector<Row> grid_family(Context& c);
// Stiff and extreme cases of the FFT ocean (stiff_fft_families.cpp).
std::vector<Row> huge_time_family(Context& c);
std::vector<Row> wind_family(Context& c);
std::vector<Row> depth_family(Context& c);
// The Gerstner height query against its steps as the steepness goes to 1 (gerstner_query_family.cpp).
std::vector<Row> gerstner_query_family(Context& c);
// The shaders' Fresnel and refraction at grazing, the critical angle and an index of 1 + 1e-6 (optics_edges_family.cpp).
std::vector<Row> optics_edges_family(Context& c);
// The FFT ocean's frame at t = 1e3 .. 1e9 s against the frame at t mod T (phase_time_family.cpp).
std::vector<Row> phase_time_family(Context& c);
// The ripple solver's error against its time step, ADI on the device and the explicit leapfrog (ripples_family.cpp).
std::vector<Row> ripples_family(Context& c);
// The GPU ocean's height against the double-precision CPU transform of the same amplitudes at time t.
double ocean_height_rel_rms(const vk::Context& ctx, const water::OceanParams& p, double t);

// A bundled scene (scenes/NAME.json under SNELL_SOURCE_DIR, or next to the executable's repository) with overrides.
scene::Scene bundled_scene(const std::string& name, const std::vector<std::string>& overrides);

// Renders `frames` frames of `s`, 1/30 s apart from t = 0, per-pass timed the
// way that is true on this device; returns the last image and the medians
// over the frames after the first (the first builds targets and, for cube
// maps, every face). Where passes are timed one submission each, the frame's
// time comes from frames - 1 more frames submitted whole.
struct Measured {
  image::FloatImage image;
  double frame_ms = 0;                                  // median, whole frames
  std::vector<std::map<std::string, double>> passes;    // each timed frame's pass times (ms) by name
  std::string timing;                                   // "per-pass-submit" | "timestamps"
  // The median over the timed frames of the summed times of the passes whose
  // names start with `prefix` (0 in a frame without them).
  double passes_ms(const std::string& prefix) const;
};
Measured measure(const vk::Context& device, const scene::Scene& s, int frames);

// One flag per pixel of the scene's image: whether `hit` says yes to the
// pixel's camera ray (the renderer's camera, through the pixel's centre).
std::vector<bool> pixel_mask(const scene::Scene& s,
                             const std::function<bool(const glm::dvec3& eye, const glm::dvec3& dir)>& hit);

} // namespace snell::app::report
