// Spectra and the embedded spectral tables.
#include <gtest/gtest.h>

#include <cmath>

#include "atmosphere/spectral_data.h"
#include "atmosphere/spectrum.h"

namespace atmosphere {
namespace {

TEST(Spectrum, UniformWavelengths) {
  const auto nm = uniform_wavelengths(48);
  ASSERT_EQ(nm.size(), 48u);
  EXPECT_DOUBLE_EQ(nm.front(), 360.0);
  EXPECT_NEAR(nm[1], 370.0, 1e-12);
  EXPECT_DOUBLE_EQ(nm.back(), 830.0);
  EXPECT_EQ(uniform_wavelengths(1), std::vector<double>{550.0});
  EXPECT_TRUE(uniform_wavelengths(0).empty());
}

TEST(Spectrum, RayleighLawRatio) {
  // Rayleigh scattering goes as lambda^-4: 440 nm scatters (680/440)^4 = 5.70x
  // more than 680 nm.
  const SpectrumSpec s = SpectrumSpec::power_law(1.24062e-6, 1000.0, 4.0);
  EXPECT_NEAR(s.at(440.0) / s.at(680.0), std::pow(680.0 / 440.0, 4.0), 1e-12);
  EXPECT_NEAR(s.at(550.0), 13.558e-6, 0.0005e-6);
}

TEST(Spectrum, TableInterpolatesAndClamps) {
  const SpectrumSpec s = SpectrumSpec::table({400.0, 500.0, 600.0}, {1.0, 3.0, 2.0});
  EXPECT_DOUBLE_EQ(s.at(450.0), 2.0);
  EXPECT_DOUBLE_EQ(s.at(550.0), 2.5);
  EXPECT_DOUBLE_EQ(s.at(300.0), 1.0);
  EXPECT_DOUBLE_EQ(s.at(900.0), 2.0);
  EXPECT_DOUBLE_EQ(s.scaled(2.0).at(500.0), 6.0);
  EXPECT_DOUBLE_EQ(SpectrumSpec::constant(4.0).at(123.0), 4.0);
}

TEST(SpectralData, TablesCoverTheVisibleRange) {
  const CmfTable& cmf = cie1931_table();
  ASSERT_EQ(cmf.nm.size(), 95u);
  EXPECT_EQ(cmf.nm.front(), 360.0);
  EXPECT_EQ(cmf.nm.back(), 830.0);
  // y_bar peaks at 1 at 555 nm.
  EXPECT_DOUBLE_EQ(cie1931_cmf(555.0).y, 1.0);
  EXPECT_NEAR(cie1931_cmf(557.5).y, 0.9975, 1e-12);
  EXPECT_EQ(cie1931_cmf(900.0).x, 0.0);
  // Solar irradiance around 550 nm (ASTM G-173 bin 550-560 nm).
  EXPECT_NEAR(astm_g173_solar_irradiance().at(555.0), 1.8504, 1e-9);
  // Ozone's Chappuis band peaks near 600 nm at ~5e-25 m^2.
  EXPECT_NEAR(ozone_cross_section_m2().at(605.0), 5.019e-25, 1e-30);
  EXPECT_GT(ozone_cross_section_m2().at(605.0), ozone_cross_section_m2().at(445.0) * 10.0);
}

}  // namespace
}  // namespace atmosphere
