// Colour conversion: spectrum -> XYZ -> linear sRGB, tone map and encoding.
#include <gtest/gtest.h>

#include <cmath>

#include "atmosphere/colour.h"
#include "atmosphere/params.h"
#include "atmosphere/reference.h"
#include "atmosphere/spectral_data.h"
#include "atmosphere/units.h"

namespace atmosphere {
namespace {

glm::dvec3 chromaticity(const glm::dvec3& xyz) { return xyz / (xyz.x + xyz.y + xyz.z); }

TEST(Colour, EqualEnergySpectrumIsAtOneThird) {
  // By construction of CIE 1931 the three CMFs have equal integrals; the 5 nm
  // table's sums agree to 3e-4 of each other (their published rounding), which
  // bounds the chromaticity's distance from 1/3 by about 1e-4.
  for (int n : {3, 16, 48, 95}) {
    const auto weights = spectrum_to_xyz_weights(uniform_wavelengths(n));
    const std::vector<double> flat(weights.size(), 1.0);
    const glm::dvec3 c = chromaticity(spectrum_to_xyz(weights, flat));
    EXPECT_NEAR(c.x, 1.0 / 3.0, 2e-4) << n;
    EXPECT_NEAR(c.y, 1.0 / 3.0, 2e-4) << n;
  }
}

TEST(Colour, LuminanceOfAFlatSpectrumIs683TimesTheYIntegral) {
  // The y_bar integral over 360-830 nm of the 5 nm table is 106.857 nm.
  const auto weights = spectrum_to_xyz_weights(uniform_wavelengths(48));
  const std::vector<double> flat(weights.size(), 1.0);
  EXPECT_NEAR(spectrum_to_xyz(weights, flat).y, 683.0 * 106.857, 683.0 * 0.01);
}

TEST(Colour, WeightsReproduceTheCmfForASampledSpectrum) {
  // At 5 nm sampling the reconstruction is exact at the table nodes, so XYZ is the
  // trapezoid sum of L * cmf: check with a linear ramp, exact under the hat basis.
  const std::vector<double> nm = uniform_wavelengths(95);  // 5 nm
  const auto weights = spectrum_to_xyz_weights(nm);
  std::vector<double> ramp;
  for (double l : nm) ramp.push_back(l / 1000.0);
  glm::dvec3 expected(0.0);
  const CmfTable& t = cie1931_table();
  for (size_t k = 0; k < t.nm.size(); ++k) {
    const double w = (k == 0 || k + 1 == t.nm.size()) ? 2.5 : 5.0;
    expected += 683.0 * w * (t.nm[k] / 1000.0) * t.xyz_bar[k];
  }
  const glm::dvec3 xyz = spectrum_to_xyz(weights, ramp);
  EXPECT_NEAR(xyz.x, expected.x, 1e-9 * expected.x);
  EXPECT_NEAR(xyz.y, expected.y, 1e-9 * expected.y);
  EXPECT_NEAR(xyz.z, expected.z, 1e-9 * expected.z);
}

TEST(Colour, WeightsFollowTheOrderOfTheWavelengths) {
  const auto sorted = spectrum_to_xyz_weights({440.0, 550.0, 680.0});
  const auto shuffled = spectrum_to_xyz_weights({680.0, 440.0, 550.0});
  EXPECT_EQ(shuffled[0], sorted[2]);
  EXPECT_EQ(shuffled[1], sorted[0]);
  EXPECT_EQ(shuffled[2], sorted[1]);
}

TEST(Colour, D65WhiteIsSrgbWhite) {
  // The matrices are given to 7 digits.
  const glm::dvec3 rgb = xyz_to_linear_srgb({0.95047, 1.0, 1.08883});
  EXPECT_NEAR(rgb.x, 1.0, 1e-4);
  EXPECT_NEAR(rgb.y, 1.0, 1e-4);
  EXPECT_NEAR(rgb.z, 1.0, 1e-4);
  const glm::dvec3 back = linear_srgb_to_xyz(xyz_to_linear_srgb({0.3, 0.5, 0.2}));
  EXPECT_NEAR(back.x, 0.3, 1e-6);
  EXPECT_NEAR(back.z, 0.2, 1e-6);
  EXPECT_NEAR(luminance_of_linear_srgb({1.0, 1.0, 1.0}), 1.0, 1e-6);
}

TEST(Colour, ToneMapAndEncoding) {
  EXPECT_EQ(tone_map({0, 0, 0}, 1.0).x, 0.0);
  EXPECT_NEAR(tone_map({1.0, 2.0, 0.0}, 1.0).y, 1.0 - std::exp(-2.0), 1e-15);
  EXPECT_LT(tone_map({1e9, 0, 0}, 1.0).x, 1.0 + 1e-15);
  EXPECT_NEAR(srgb_encode(0.0031308), 12.92 * 0.0031308, 1e-12);
  // Both branches of the curve meet at the threshold (continuity to 1e-4).
  EXPECT_NEAR(srgb_encode(0.0031308), 1.055 * std::pow(0.0031308, 1.0 / 2.4) - 0.055, 1e-4);
  EXPECT_NEAR(srgb_encode(0.5), 0.735357, 1e-6);
  EXPECT_EQ(to_srgb8(0.0), 0);
  EXPECT_EQ(to_srgb8(1.0), 255);
  EXPECT_EQ(to_srgb8(2.0), 255);
  EXPECT_EQ(to_srgb8(0.2), 124);  // 0.2 encodes to 0.4845, 123.55 in 8 bits
}

// README (the output formats): a sunset horizon is outside the sRGB gamut. The
// spectrum is non-negative at every wavelength and so is its XYZ, but its linear
// sRGB has a negative blue channel; PFM and EXR keep it, the tone map of a PNG
// clamps it to 0.
TEST(Colour, SunsetHorizonIsOutsideTheSrgbGamutAndThePngClampsIt) {
  const AtmosphereParams earth = earth_preset();
  ReferenceOptions options;
  options.sun_disk = false;
  const ReferenceIntegrator reference(earth, options);
  // On the ground, looking at the horizon toward the sun on the horizon.
  const glm::dvec3 toward_sun(1.0, 0.0, 0.0);
  const RayResult ray = reference.trace({0.0, 0.0, earth.bottom_radius_m}, toward_sun, toward_sun);
  for (const double radiance : ray.radiance) EXPECT_GE(radiance, 0.0);
  const glm::dvec3 xyz =
      spectrum_to_xyz(spectrum_to_xyz_weights(options.wavelengths_nm), ray.radiance);
  EXPECT_GT(xyz.x, 0.0);
  EXPECT_GT(xyz.y, 0.0);
  EXPECT_GT(xyz.z, 0.0);
  const glm::dvec3 rgb = xyz_to_linear_srgb(xyz);
  EXPECT_GT(rgb.x, 0.0);
  EXPECT_GT(rgb.y, 0.0);
  EXPECT_LT(rgb.z, 0.0) << "linear sRGB (" << rgb.x << ", " << rgb.y << ", " << rgb.z << ")";
  EXPECT_EQ(tone_map(rgb, 1e-4).z, 0.0);
}

}  // namespace
}  // namespace atmosphere
