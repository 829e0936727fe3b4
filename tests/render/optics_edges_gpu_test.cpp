// The shaders' optics at the edges of their domain (shaders/optics_probe.comp
// through engine/render/optics_probe): common.glsl's exact Fresnel and
// Schlick's, and GLSL's refract(), in float on the device, against
// engine/optics in double (which shares no code with them):
// - at grazing incidence (cos_i from 1e-1 down to 0), from air into water
//   and glass;
// - about the critical angle from inside water and glass (cos_i within
//   1e-2 .. 1e-7 of cos_c either side), where 1 - eta^2 sin^2 cancels;
// - at an index of 1 + 1e-6 either way, where common.glsl's
//   cos2_transmitted keeps the digits that 1 - eta^2 sin^2 lost.
// Everything stays finite and in range. The evaluation error is measured
// against the double formula at the float-rounded inputs (what the shader
// was given): within 4e-6 in F and 2e-6 rad in the refracted direction,
// except where the formula itself is ill-conditioned, next to the critical
// angle, where the bound is what the formula moves by over 4 float ulps of
// cos_i there.
#include "engine/optics/fresnel.hpp"
#include "engine/optics/refraction.hpp"
#include "engine/render/optics_probe.hpp"
#include "tests/support/vulkan_fixture.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace snell::test {
namespace {

struct Edge {
  const char* where;
  render::OpticsCase c;
};

std::vector<Edge> edge_cases() {
  std::vector<Edge> out;
  for (const double n : {1.333, 1.5}) {
    const double f0 = std::pow((n - 1) / (n + 1), 2);
    for (int k = 1; k <= 7; ++k) out.push_back({"grazing", {std::pow(10.0, -k), 1.0 / n, f0}});
    out.push_back({"grazing", {0.0, 1.0 / n, f0}});
    const double cos_c = std::sqrt(1.0 - 1.0 / (n * n));  // inside, against air
    for (int k = 2; k <= 7; ++k)
      for (const double s : {-1.0, 1.0}) out.push_back({"critical", {cos_c + s * std::pow(10.0, -k), n, f0}});
  }
  for (const double eta : {1.0 + 1e-6, 1.0 / (1.0 + 1e-6)})
    for (const double c : {1.0, 0.5, 1e-3}) out.push_back({"ior-1", {c, eta, 1e-14}});
  return out;
}

double to_f(double x) { return double(float(x)); }
// engine/optics: eta there is the far index over the near one.
double fresnel64(double cos_i, double eta) { return optics::fresnel_exact(cos_i, 1.0 / eta); }
// The refracted direction in the plane of incidence, (0, 0) under TIR.
glm::dvec2 refract64(double cos_i, double eta) {
  const double sin_i = std::sqrt(std::max(1.0 - cos_i * cos_i, 0.0));
  const auto t = optics::refract({sin_i, -cos_i, 0}, {0, 1, 0}, eta);
  return t ? glm::dvec2(t->x, t->y) : glm::dvec2(0.0);
}

class OpticsEdgesGpuTest : public VulkanTest {};

TEST_F(OpticsEdgesGpuTest, FresnelAndRefractionStayFiniteAndNearTheDoubleFormulas) {
  const auto edges = edge_cases();
  std::vector<render::OpticsCase> cases;
  for (const Edge& e : edges) cases.push_back(e.c);
  const auto got = render::probe_optics(ctx(), cases);
  ASSERT_EQ(got.size(), edges.size());
  double worst_f = 0, worst_t = 0;
  for (size_t i = 0; i < edges.size(); ++i) {
    const auto& [where, c] = edges[i];
    const auto& r = got[i];
    SCOPED_TRACE(testing::Message() << where << " cos_i = " << c.cos_i << " eta = " << c.eta);
    ASSERT_TRUE(std::isfinite(r.fresnel) && std::isfinite(r.schlick) && std::isfinite(r.refracted.x) &&
                std::isfinite(r.refracted.y));
    EXPECT_GE(r.fresnel, 0.0);
    EXPECT_LE(r.fresnel, 1.0);
    EXPECT_GE(r.schlick, 0.0);
    EXPECT_LE(r.schlick, 1.0 + 1e-7);
    // At the float inputs: the shader's evaluation, not its inputs' rounding.
    const double cf = to_f(c.cos_i), ef = to_f(c.eta);
    const double f = fresnel64(cf, ef);
    const glm::dvec2 t = refract64(cf, ef);
    // The formula's own change over 4 ulps of cos_i about the input.
    const double ulp4 = 4.0 * std::max(std::abs(double(std::nextafter(float(cf), 2.0f)) - cf), 1e-45);
    const double lo = std::max(cf - ulp4, 0.0), hi = std::min(cf + ulp4, 1.0);
    const double f_cond = std::abs(fresnel64(hi, ef) - fresnel64(lo, ef));
    const double t_cond = glm::length(refract64(hi, ef) - refract64(lo, ef));
    EXPECT_LE(std::abs(r.fresnel - f), 4e-6 + f_cond);
    EXPECT_LE(std::abs(r.schlick - optics::fresnel_schlick(cf, to_f(c.f0))), 4e-6);
    // refract() is 0 under TIR in both; a unit vector otherwise.
    EXPECT_LE(glm::length(r.refracted - t), 2e-6 + t_cond);
    if (t == glm::dvec2(0.0) && t_cond == 0) {
      EXPECT_EQ(r.fresnel, 1.0);
    }
    worst_f = std::max(worst_f, std::abs(r.fresnel - f) - f_cond);
    worst_t = std::max(worst_t, glm::length(r.refracted - t) - t_cond);
  }
  std::printf("  %zu cases: worst Fresnel error less its conditioning bound %.3g, refracted direction %.3g\n",
              edges.size(), worst_f, worst_t);
}

// At an index of 1 + 1e-6 a float holds 1 + 9.54e-7 (the nearest float),
// which moves F, nearly (n - 1)^2, by up to 9%: that is the inputs'
// rounding, and the total error is it plus the evaluation's. The
// evaluation at the float index must be within what the Fresnel amplitudes'
// own cancellation costs (r_s's numerator eta cos_i - cos_t loses a few
// float ulps relative to cos_i: |dF| <= 4 sqrt(F) 2^-23) and 1e-7 in the
// refracted direction, grazing incidence included: common.glsl's
// cos2_transmitted does not cancel there (the textbook 1 - eta^2 sin^2 did,
// and was off by 5.5e-4 in F, 7.6e-3 of it, at cos_i = 1e-3).
TEST_F(OpticsEdgesGpuTest, AnIndexOfOnePlusAMillionthIsEvaluatedToTheFloatIndex) {
  const double n = 1.0 + 1e-6;
  std::vector<render::OpticsCase> cases;
  for (const double eta : {1.0 / n, n})
    for (const double c : {1.0, 0.5, 0.1, 1e-2, 1e-3}) cases.push_back({c, eta, 0.0});
  const auto got = render::probe_optics(ctx(), cases);
  for (size_t i = 0; i < cases.size(); ++i) {
    const double c = cases[i].cos_i, eta = cases[i].eta, ef = to_f(eta);
    SCOPED_TRACE(testing::Message() << "cos_i = " << c << " eta = " << eta);
    const double f = fresnel64(c, ef), bound = 4.0 * std::sqrt(f) * std::ldexp(1.0, -23) + 1e-13;
    EXPECT_LE(std::abs(got[i].fresnel - f), bound);
    EXPECT_LE(glm::length(got[i].refracted - refract64(c, ef)), 1e-7);
    EXPECT_LE(std::abs(got[i].fresnel - fresnel64(c, eta)), std::abs(f - fresnel64(c, eta)) + bound);
  }
}

} // namespace
} // namespace snell::test
