// Metals (engine/optics/metals.cpp): the colour of each measured metal against
// the seed lecture's R0 table, and the colour matching fit against the CIE
// 1931 table it approximates.
#include "engine/optics/metals.hpp"
#include "engine/optics/fresnel.hpp"
#include "engine/core/error.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace snell::optics {
namespace {

// CIE 1931 2-degree observer, CIE 015:2004 table T.4: ybar(555) = 1.000000,
// xbar(600) = 1.062200, zbar(450) = 1.772110. The fit's stated accuracy is a
// few percent of the peak; these are held to 2%.
TEST(Metals, ColourMatchingFitFollowsTheCieTable) {
  EXPECT_NEAR(cie_xyz_fit(555).y, 1.000000, 0.02);
  EXPECT_NEAR(cie_xyz_fit(600).x, 1.062200, 0.02);
  EXPECT_NEAR(cie_xyz_fit(450).z, 1.772110, 0.035);
  EXPECT_NEAR(cie_xyz_fit(700).z, 0.0, 1e-3);  // no blue response in the red
}

// The issue: conductor F0 from a complex IOR is within 0.1 of the seed's table
// per channel. Both the spectral colour and the per-channel complex indices
// the exact Fresnel uses are held to it.
TEST(Metals, NormalIncidenceColourMatchesTheSeedTable) {
  for (Metal m : kMetals) {
    SCOPED_TRACE(to_string(m));
    const glm::dvec3 seed = seed_r0(m), spectral = spectral_f0_srgb(m);
    const auto ior = channel_ior(m);
    std::printf("  %-8s seed (%.2f %.2f %.2f)  measured (%.3f %.3f %.3f)  n+ik R %.3f+%.3fi G %.3f+%.3fi B %.3f+%.3fi\n",
                to_string(m).c_str(), seed.r, seed.g, seed.b, spectral.r, spectral.g, spectral.b, ior[0].real(),
                ior[0].imag(), ior[1].real(), ior[1].imag(), ior[2].real(), ior[2].imag());
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(spectral[c], seed[c], 0.1) << "channel " << c;
      EXPECT_NEAR(reflectance_f0(ior[c]), seed[c], 0.1) << "channel " << c;
      // The channel's colour, up to the band's highest measured reflectance.
      EXPECT_NEAR(reflectance_f0(ior[c]), spectral[c], 0.05) << "channel " << c;
      EXPECT_GE(ior[c].imag(), 0.0);
    }
  }
  // Gold is yellow and copper red: their blue is well under their red.
  EXPECT_LT(spectral_f0_srgb(Metal::Gold).b, 0.5 * spectral_f0_srgb(Metal::Gold).r);
  EXPECT_LT(spectral_f0_srgb(Metal::Copper).b, 0.7 * spectral_f0_srgb(Metal::Copper).r);
}

TEST(Metals, TableLookupInterpolatesBetweenRows) {
  for (Metal m : kMetals) {
    const auto& t = measured_ior(m);
    ASSERT_GE(t.size(), 10u);
    EXPECT_LE(t.front().wavelength_nm, 390.0) << to_string(m);
    EXPECT_GE(t.back().wavelength_nm, 750.0) << to_string(m);
    for (size_t i = 0; i + 1 < t.size(); ++i) {
      EXPECT_LT(t[i].wavelength_nm, t[i + 1].wavelength_nm);
      const auto at = ior_at(m, t[i].wavelength_nm);
      EXPECT_DOUBLE_EQ(at.real(), t[i].n);
      EXPECT_DOUBLE_EQ(at.imag(), t[i].k);
      const auto mid = ior_at(m, 0.5 * (t[i].wavelength_nm + t[i + 1].wavelength_nm));
      EXPECT_NEAR(mid.real(), 0.5 * (t[i].n + t[i + 1].n), 1e-12);
    }
  }
  // Johnson & Christy's gold row at 548.6 nm (n = 0.43, k = 2.455) and the
  // reflectance it implies, ((n-1)^2 + k^2)/((n+1)^2 + k^2) = 0.786916.
  EXPECT_NEAR(reflectance_f0(ior_at(Metal::Gold, 548.6)), 0.786916, 1e-6);
  EXPECT_THROW(ior_at(Metal::Gold, 200.0), snell::Error);
}

TEST(Metals, ConductorsReflectMoreTowardGrazing) {
  for (Metal m : kMetals)
    for (const auto& eta : channel_ior(m)) {
      EXPECT_NEAR(fresnel_exact(0.0, eta), 1.0, 1e-12) << to_string(m);
      EXPECT_GT(fresnel_exact(std::cos(60 * 3.14159265358979 / 180), eta), fresnel_exact(1.0, eta) - 0.02)
          << to_string(m);
    }
}

} // namespace
} // namespace snell::optics
