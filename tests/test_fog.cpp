// The fog medium's derived quantities (fog.cpp): its largest extinction over
// 360-830 nm and the column density at which max_opacity ends it, against closed
// forms.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "atmosphere/fog.h"

namespace atmosphere {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

FogParams medium(const SpectrumSpec& extinction_per_m, double max_opacity) {
  FogParams f;
  f.mode = FogMode::kMedium;
  f.extinction_per_m = extinction_per_m;
  f.max_opacity = max_opacity;
  return f;
}

TEST(FogMaxExtinction, IsTheLargestValueOverTheVisibleRange) {
  EXPECT_EQ(fog_max_extinction_per_m(medium(SpectrumSpec::constant(2e-3), 1.0)), 2e-3);
  // 1e-3 (lambda / 550 nm)^-1 is largest at 360 nm: 1e-3 * 550 / 360.
  EXPECT_NEAR(fog_max_extinction_per_m(medium(SpectrumSpec::power_law(1e-3, 550.0, 1.0), 1.0)),
              1e-3 * 550.0 / 360.0, 1e-18);
  // A table's largest node inside the range.
  EXPECT_EQ(fog_max_extinction_per_m(
                medium(SpectrumSpec::table({400.0, 500.0, 600.0}, {1e-3, 4e-3, 2e-3}), 1.0)),
            4e-3);
}

// The GL modes have no medium: no extinction, whatever extinction_per_m holds.
TEST(FogMaxExtinction, IsZeroForTheGlModes) {
  for (FogMode mode : {FogMode::kLinear, FogMode::kExp, FogMode::kExp2}) {
    FogParams f = medium(SpectrumSpec::constant(5e-3), 0.5);
    f.mode = mode;
    EXPECT_EQ(fog_max_extinction_per_m(f), 0.0) << static_cast<int>(mode);
    EXPECT_EQ(fog_cutoff_column_m(f), kInf) << static_cast<int>(mode);
  }
}

// The cutoff column X solves 1 - exp(-k X) = max_opacity: X = -ln(1 - max_opacity) / k.
TEST(FogCutoffColumn, ReachesMaxOpacityAtTheLargestExtinction) {
  const double k = 2e-3;  // m^-1
  const double half = fog_cutoff_column_m(medium(SpectrumSpec::constant(k), 0.5));
  EXPECT_NEAR(half, std::log(2.0) / k, 1e-12);  // 346.57 m
  EXPECT_NEAR(1.0 - std::exp(-k * half), 0.5, 1e-15);

  // max_opacity = 1 - e^-3: an optical depth of exactly 3.
  const double three = fog_cutoff_column_m(medium(SpectrumSpec::constant(k), 1.0 - std::exp(-3.0)));
  EXPECT_NEAR(three * k, 3.0, 1e-14);

  // A power law reaches the optical depth first at its largest value (360 nm).
  const double k_max = 1e-3 * 550.0 / 360.0;
  EXPECT_NEAR(fog_cutoff_column_m(medium(SpectrumSpec::power_law(1e-3, 550.0, 1.0), 0.5)),
              std::log(2.0) / k_max, 1e-10);

  // A tiny opacity, where 1 - max_opacity would lose digits: X = -ln(1 - 1e-12) / k,
  // -ln(1 - x) = x + x^2/2 + ...
  EXPECT_NEAR(fog_cutoff_column_m(medium(SpectrumSpec::constant(k), 1e-12)), 1e-12 / k,
              1e-12 / k * 1e-10);
}

TEST(FogCutoffColumn, EndsOfTheRange) {
  // max_opacity 1 keeps all of the fog.
  EXPECT_EQ(fog_cutoff_column_m(medium(SpectrumSpec::constant(2e-3), 1.0)), kInf);
  // No extinction never reaches any opacity.
  EXPECT_EQ(fog_cutoff_column_m(medium(SpectrumSpec::constant(0.0), 0.5)), kInf);
  // max_opacity 0: no fog at all.
  EXPECT_EQ(fog_cutoff_column_m(medium(SpectrumSpec::constant(2e-3), 0.0)), 0.0);
}

}  // namespace
}  // namespace atmosphere
