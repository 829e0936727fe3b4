// Orientation of the shared OpenEXR maps env/OrientationLatLong.exr and
// env/OrientationCube.exr looked up through snell's direction -> pixel code.
//
// What the maps encode (inspected by eye, full-resolution crops): light-blue
// text on white with pink grid lines; at each axis direction +X, -X, +Y,
// -Y, +Z, -Z there is a dark-red corner marker (R ~ 0.2-0.45, G, B < 0.04)
// whose corner sits exactly on the axis, with a black label ("+X", "-Z", ...)
// next to it. There is no per-axis colour, so the tests check:
//  1. the dark-red marker is hit at all six world axes in both maps, while
//     dark-red pixels are rare overall (so hitting six by chance is unlikely);
//  2. the labelled neighbourhood around each axis in the lat-long map matches
//     the SAME axis of the cube map better than any other axis (so the two
//     OpenEXR conventions agree on which axis is which);
//  3. lat-long and cube agree at 200 random directions.
#include "engine/image/envmap_dirs.hpp"
#include "engine/image/envmap_sample.hpp"
#include "engine/image/exr_read.hpp"
#include "test_assets.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

using namespace snell::image;

namespace {

struct Maps {
  EnvMap latlong, cube;
};

const glm::dvec3 kAxes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
const char* kAxisNames[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

// Marker / label ink: dark red or black (the text is light blue, the grid pink, the background white).
bool dark_red(const float* p) { return p[0] < 0.6f && p[1] < 0.1f && p[2] < 0.1f; }

// Is there a dark-red pixel within +-r pixels of the nearest pixel to dir?
bool marker_near(const EnvMap& env, const glm::dvec3& dir, int r) {
  const glm::dvec2 p = envmap_pixel_position(env, dir);
  const FloatImage& im = env.image;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const long x = std::clamp(std::lround(p.x) + dx, 0l, long(im.width) - 1);
      const long y = std::clamp(std::lround(p.y) + dy, 0l, long(im.height) - 1);
      if (dark_red(im.pixel(uint32_t(x), uint32_t(y)))) return true;
    }
  return false;
}

double dark_red_fraction(const FloatImage& im) {
  size_t n = 0;
  for (uint32_t y = 0; y < im.height; ++y)
    for (uint32_t x = 0; x < im.width; ++x) n += dark_red(im.pixel(x, y));
  return double(n) / (double(im.width) * im.height);
}

float luma(const glm::vec4& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }
// 1 for marker/label ink, 0 elsewhere: isolates the axis labels from the shared background text.
float ink(const glm::vec4& c) { return (c.r < 0.6f && c.g < 0.1f && c.b < 0.1f) ? 1.0f : 0.0f; }

// Mean luminance over a small cone (7x7 samples, +-half_angle) around dir.
float cone_luma(const EnvMap& env, glm::dvec3 dir, double half_angle) {
  dir = glm::normalize(dir);
  const glm::dvec3 up = std::abs(dir.y) > 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
  const glm::dvec3 r = glm::normalize(glm::cross(up, dir)), u = glm::cross(dir, r);
  float sum = 0;
  for (int j = -3; j <= 3; ++j)
    for (int i = -3; i <= 3; ++i)
      sum += luma(sample_envmap_nearest(env, dir + std::tan(half_angle * i / 3) * r + std::tan(half_angle * j / 3) * u));
  return sum / 49;
}

// A 41x41 luminance patch spanning +-12 degrees around axis a, in a frame fixed per axis.
std::vector<float> patch(const EnvMap& env, const glm::dvec3& a) {
  const glm::dvec3 up = std::abs(a.y) > 0.5 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
  const glm::dvec3 r = glm::normalize(glm::cross(up, a)), u = glm::cross(a, r);
  std::vector<float> out;
  const double step = std::tan(12.0 * std::numbers::pi / 180) / 20;
  for (int j = -20; j <= 20; ++j)
    for (int i = -20; i <= 20; ++i) out.push_back(ink(sample_envmap_nearest(env, a + i * step * r + j * step * u)));
  return out;
}

double ncc(const std::vector<float>& a, const std::vector<float>& b) {
  double ma = 0, mb = 0;
  for (size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
  ma /= double(a.size());
  mb /= double(b.size());
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb + 1e-30);
}

class EnvmapOrientation : public ::testing::Test {
protected:
  void SetUp() override {
    const auto dir = test::assets_dir() / "openexr-images" / "env";
    SNELL_REQUIRE_ASSET_DIR(dir);
    maps_.latlong = read_envmap(dir / "OrientationLatLong.exr");
    maps_.cube = read_envmap(dir / "OrientationCube.exr");
  }
  Maps maps_;
};

TEST_F(EnvmapOrientation, LayoutsAreDetected) {
  EXPECT_EQ(maps_.latlong.layout, EnvMap::Layout::LatLong);
  EXPECT_EQ(maps_.cube.layout, EnvMap::Layout::Cube);
  EXPECT_EQ(maps_.cube.image.height, 6 * maps_.cube.image.width);
}

TEST_F(EnvmapOrientation, AxisMarkersAreAtTheWorldAxes) {
  const double fl = dark_red_fraction(maps_.latlong.image), fc = dark_red_fraction(maps_.cube.image);
  std::printf("marker/label ink pixel fraction: latlong %.4f cube %.4f\n", fl, fc);
  EXPECT_LT(fl, 0.02);
  EXPECT_LT(fc, 0.02);
  for (int a = 0; a < 6; ++a) {
    for (const EnvMap* env : {&maps_.latlong, &maps_.cube}) {
      const glm::dvec2 p = envmap_pixel_position(*env, kAxes[a]);
      const glm::vec4 c = sample_envmap_nearest(*env, kAxes[a]);
      std::printf("%s %-7s pixel (%7.1f, %7.1f) rgba (%.3f %.3f %.3f %.3f)\n", kAxisNames[a],
                  layout_name(env->layout), p.x, p.y, c.r, c.g, c.b, c.a);
      EXPECT_TRUE(marker_near(*env, kAxes[a], 2)) << kAxisNames[a] << " in " << layout_name(env->layout);
    }
  }
  // Negative control: 20 degrees off each axis there is no marker.
  for (int a = 0; a < 6; ++a) {
    const glm::dvec3 off = kAxes[a] + 0.36 * kAxes[(a + 2) % 6] + 0.36 * kAxes[(a + 4) % 6];
    EXPECT_FALSE(marker_near(maps_.latlong, off, 2) && marker_near(maps_.cube, off, 2)) << kAxisNames[a];
  }
}

TEST_F(EnvmapOrientation, AxisLabelsAgreeBetweenLatLongAndCube) {
  std::vector<float> pl[6], pc[6];
  for (int a = 0; a < 6; ++a) {
    pl[a] = patch(maps_.latlong, kAxes[a]);
    pc[a] = patch(maps_.cube, kAxes[a]);
  }
  for (int a = 0; a < 6; ++a) {
    const double same = ncc(pl[a], pc[a]);
    double best_other = -1;
    int best_b = -1;
    for (int b = 0; b < 6; ++b)
      if (b != a && ncc(pl[a], pc[b]) > best_other) best_other = ncc(pl[a], pc[b]), best_b = b;
    std::printf("%s: ncc same axis %.3f, best other %.3f (%s)\n", kAxisNames[a], same, best_other, kAxisNames[best_b]);
    EXPECT_GT(same, 0.6) << kAxisNames[a];
    // Measured margins are 0.07 to 0.23; 0.04 keeps the check strict but not brittle.
    EXPECT_GT(same, best_other + 0.04) << kAxisNames[a] << " vs " << kAxisNames[best_b];
  }
}

TEST_F(EnvmapOrientation, LatLongAndCubeAgreeAtRandomDirections) {
  // Both maps resolve ~0.35 deg per pixel; values are compared as mean
  // luminance over a +-1 degree cone. Tolerance: mean |difference| < 0.03
  // and 90% of directions within 0.08 (luminance is in [0, 1]). A mirrored
  // lookup (x -> -x in the cube) must do much worse, proving the check bites.
  std::mt19937 rng(4);
  std::normal_distribution<double> n(0, 1);
  const double half = 1.0 * std::numbers::pi / 180;
  std::vector<double> diff, mirrored;
  for (int i = 0; i < 200; ++i) {
    const glm::dvec3 d(n(rng), n(rng), n(rng));
    const float l = cone_luma(maps_.latlong, d, half);
    diff.push_back(std::abs(l - cone_luma(maps_.cube, d, half)));
    mirrored.push_back(std::abs(l - cone_luma(maps_.cube, {-d.x, d.y, d.z}, half)));
  }
  auto mean = [](const std::vector<double>& v) { double s = 0; for (double x : v) s += x; return s / double(v.size()); };
  std::vector<double> sorted = diff;
  std::sort(sorted.begin(), sorted.end());
  const double p90 = sorted[179], mean_d = mean(diff), mean_m = mean(mirrored);
  std::printf("latlong vs cube at 200 directions: mean |dL| %.4f, p90 %.4f, max %.4f; mirrored mean %.4f\n", mean_d,
              p90, sorted.back(), mean_m);
  EXPECT_LT(mean_d, 0.03);
  EXPECT_LT(p90, 0.08);
  EXPECT_GT(mean_m, 3 * mean_d);
}

} // namespace
