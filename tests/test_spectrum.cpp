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

// max_value is the largest value over 360-830 nm: a power law's at one end, a
// table's at an end or at a node inside the range.
TEST(Spectrum, MaxValueOverTheVisibleRange) {
  EXPECT_EQ(SpectrumSpec::constant(3.0).max_value(), 3.0);
  EXPECT_EQ(SpectrumSpec::constant(-2.0).max_value(), -2.0);
  // Falling with wavelength: largest at 360 nm, (550/360)^4.
  EXPECT_NEAR(SpectrumSpec::power_law(1.0, 550.0, 4.0).max_value(),
              (550.0 * 550.0 * 550.0 * 550.0) / (360.0 * 360.0 * 360.0 * 360.0), 1e-14);
  // Rising with wavelength: largest at 830 nm, 830/550.
  EXPECT_NEAR(SpectrumSpec::power_law(1.0, 550.0, -1.0).max_value(), 830.0 / 550.0, 1e-15);
  // A negative power law is largest where its magnitude is smallest: at 830 nm.
  EXPECT_NEAR(SpectrumSpec::power_law(-1.0, 550.0, 1.0).max_value(), -550.0 / 830.0, 1e-15);
  // A peak at an inner node.
  EXPECT_EQ(SpectrumSpec::table({400.0, 500.0, 600.0}, {1.0, 5.0, 2.0}).max_value(), 5.0);
  // Clamped outside the table: the end values.
  EXPECT_EQ(SpectrumSpec::table({400.0, 700.0}, {1.0, 2.0}).max_value(), 2.0);
  EXPECT_EQ(SpectrumSpec::table({550.0}, {7.0}).max_value(), 7.0);
  // Nodes outside 360-830 nm do not count; the value at the range's end does:
  // 10 + (360 - 300) / 100 * (0 - 10) = 4 at 360 nm, 10 * 30 / 100 = 3 at 830 nm.
  EXPECT_NEAR(SpectrumSpec::table({300.0, 400.0}, {10.0, 0.0}).max_value(), 4.0, 1e-14);
  EXPECT_NEAR(SpectrumSpec::table({800.0, 900.0}, {0.0, 10.0}).max_value(), 3.0, 1e-14);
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
