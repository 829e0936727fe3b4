// The objects' material functions on the device (shaders/material_probe.comp
// through engine/render/material_probe, calling object_shading.glsl as
// object.frag does) against double-precision formulas that share no code
// with them: the exact conductor Fresnel reflectance (engine/optics, for the
// five metals' channel indices from grazing to normal incidence), Schlick's,
// the GGX distribution D = a^2 / (pi ((n.h)^2 (a^2 - 1) + 1)^2) and the
// height-correlated Smith visibility
// V = 1/2 / (n.l sqrt((n.v)^2 (1 - a^2) + a^2) + n.v sqrt((n.l)^2 (1 - a^2) + a^2)),
// each at the float-rounded inputs the shader was given: within 1e-5
// (absolute for the reflectances in [0, 1], relative for D and V), as the
// issue asks of shader values against the CPU.
#include "engine/optics/fresnel.hpp"
#include "engine/optics/metals.hpp"
#include "engine/render/material_probe.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <cmath>
#include <complex>
#include <numbers>

namespace snell::test {
namespace {

double f(double x) { return double(float(x)); }

double ggx_d(double nh, double a) {
  const double d = nh * nh * (a * a - 1.0) + 1.0;
  return a * a / (std::numbers::pi * d * d);
}
double smith_v(double nl, double nv, double a) {
  const double a2 = a * a;
  return 0.5 / (nl * std::sqrt(nv * nv * (1 - a2) + a2) + nv * std::sqrt(nl * nl * (1 - a2) + a2));
}

class MaterialProbeGpuTest : public VulkanTest {};

TEST_F(MaterialProbeGpuTest, ShaderValuesMatchTheDoubleFormulasTo1e5) {
  std::vector<render::MaterialCase> cases;
  for (const auto metal : {optics::Metal::Gold, optics::Metal::Silver, optics::Metal::Copper, optics::Metal::Iron,
                           optics::Metal::Aluminum})
    for (const auto& eta : optics::channel_ior(metal))
      for (const double c : {1.0, 0.8, 0.5, 0.2, 0.1, 1e-2, 1e-3, 0.0})
        for (const double f0 : {0.02, 0.04, 0.95})
          cases.push_back({.cos_i = c, .n = eta.real(), .k = eta.imag(), .f0 = f0});
  for (const double a : {0.0025, 0.01, 0.0625, 0.25, 0.5625, 1.0})  // roughness 0.05 .. 1
    for (const double nh : {1.0, 0.9999, 0.999, 0.99, 0.9, 0.5, 0.1, 0.0})
      for (const double nl : {1.0, 0.5, 0.1, 0.01})
        for (const double nv : {1.0, 0.3, 0.02})
          cases.push_back({.alpha = a, .nh = nh, .nl = nl, .nv = nv});
  const auto got = render::probe_materials(ctx(), cases);
  ASSERT_EQ(got.size(), cases.size());
  double worst[4] = {0, 0, 0, 0};
  for (size_t i = 0; i < cases.size(); ++i) {
    const auto& c = cases[i];
    const double cos_i = f(c.cos_i), a = f(c.alpha);
    const double conductor = optics::fresnel_exact(cos_i, std::complex<double>(f(c.n), f(c.k)));
    const double schlick = f(c.f0) + (1 - f(c.f0)) * std::pow(1 - cos_i, 5);
    const double e[4] = {std::abs(got[i].conductor - conductor), std::abs(got[i].schlick - schlick),
                         std::abs(got[i].ggx_d / ggx_d(f(c.nh), a) - 1),
                         std::abs(got[i].smith_v / smith_v(f(c.nl), f(c.nv), a) - 1)};
    for (int k = 0; k < 4; ++k) {
      ASSERT_TRUE(std::isfinite(e[k])) << "case " << i << " function " << k;
      worst[k] = std::max(worst[k], e[k]);
    }
    EXPECT_LE(e[0], 1e-5) << "conductor at cos_i " << c.cos_i << ", n " << c.n << ", k " << c.k << ": " << got[i].conductor;
    EXPECT_LE(e[1], 1e-5) << "Schlick at cos_i " << c.cos_i << ", f0 " << c.f0;
    EXPECT_LE(e[2], 1e-5) << "GGX D at n.h " << c.nh << ", alpha " << c.alpha << ": " << got[i].ggx_d;
    EXPECT_LE(e[3], 1e-5) << "Smith V at n.l " << c.nl << ", n.v " << c.nv << ", alpha " << c.alpha;
  }
  std::printf("  %zu cases: worst conductor %.2e, Schlick %.2e, GGX D %.2e (relative), Smith V %.2e (relative)\n",
              cases.size(), worst[0], worst[1], worst[2], worst[3]);
}

} // namespace
} // namespace snell::test
