// AtmosphereParams: defaults, presets (their physical values) and validate(),
// whose every message must name the field (as its JSON path), the value and the
// valid range, the fog section's included.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "atmosphere/fog.h"
#include "atmosphere/params.h"
#include "atmosphere/profile.h"
#include "atmosphere/spectral_data.h"
#include "atmosphere/units.h"
#include "support/message_lines.h"

namespace atmosphere {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using testing::has_line_with_all;
using testing::lines_of;

// validate() fails and one line of its message holds every one of `parts` (the
// field's path, its value and its valid range).
::testing::AssertionResult HasProblem(const AtmosphereParams& params,
                                      const std::vector<std::string>& parts) {
  const Status status = validate(params);
  if (status.ok()) return ::testing::AssertionFailure() << "validate() accepted the parameters";
  return has_line_with_all(status.message(), parts);
}

size_t problem_count(const AtmosphereParams& params) {
  const Status status = validate(params);
  return status.ok() ? 0 : lines_of(status.message()).size();
}

// --- Defaults and presets ------------------------------------------------------

TEST(Params, DefaultIsAnEmptyEarthSizedAtmosphereLitByTheAstmSun) {
  const AtmosphereParams p;
  EXPECT_EQ(p.bottom_radius_m, 6360e3);
  EXPECT_EQ(p.top_radius_m, 6420e3);
  EXPECT_FALSE(p.rayleigh.has_value());
  EXPECT_FALSE(p.mie.has_value());
  EXPECT_FALSE(p.ozone.has_value());
  EXPECT_EQ(p.ground_albedo.kind, SpectrumSpec::Kind::kConstant);
  EXPECT_EQ(p.ground_albedo.value, 0.0);
  const SpectrumSpec& astm = astm_g173_solar_irradiance();
  EXPECT_EQ(p.solar_irradiance.kind, SpectrumSpec::Kind::kTable);
  EXPECT_EQ(p.solar_irradiance.nm, astm.nm);
  EXPECT_EQ(p.solar_irradiance.values, astm.values);
  EXPECT_EQ(p.sun_angular_radius_rad, 0.004675);
  EXPECT_FALSE(p.fog.has_value());
  EXPECT_TRUE(validate(p).ok()) << validate(p).message();
}

TEST(Params, EveryPresetIsValidAndReachableByName) {
  const std::vector<std::string> names = preset_names();
  ASSERT_EQ(names, (std::vector<std::string>{"earth", "earth-hazy", "earth-rayleigh-only"}));
  for (const auto& name : names) {
    const Result<AtmosphereParams> p = preset(name);
    ASSERT_TRUE(p.ok()) << name << ": " << p.message();
    EXPECT_TRUE(validate(*p).ok()) << name << ": " << validate(*p).message();
  }
  EXPECT_EQ(preset("earth-hazy")->mie->g, earth_hazy_preset().mie->g);
  EXPECT_FALSE(preset("earth-rayleigh-only")->mie.has_value());
}

TEST(Params, UnknownPresetListsTheValidNames) {
  const Result<AtmosphereParams> p = preset("mars");
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.message().find("\"mars\""), std::string::npos) << p.message();
  for (const auto& name : preset_names()) {
    EXPECT_NE(p.message().find(name), std::string::npos) << p.message();
  }
}

TEST(Params, EarthGeometryGroundAndSun) {
  const AtmosphereParams p = earth_preset();
  EXPECT_EQ(p.bottom_radius_m, 6360e3);
  EXPECT_EQ(p.top_radius_m, 6420e3);
  EXPECT_EQ(p.ground_albedo.at(550.0), 0.1);
  EXPECT_EQ(p.ground_albedo.at(400.0), 0.1);
  EXPECT_EQ(p.sun_angular_radius_rad, 0.004675);
  EXPECT_EQ(p.solar_irradiance.values, astm_g173_solar_irradiance().values);
}

// The quoted values have 4, 5 and 3 significant digits: the tolerance is half a
// unit in the last quoted digit.
TEST(Params, EarthRayleighMatchesTheQuotedCoefficients) {
  const AtmosphereParams p = earth_preset();
  ASSERT_TRUE(p.rayleigh.has_value());
  const SpectrumSpec& beta = p.rayleigh->scattering_per_m;
  EXPECT_NEAR(beta.at(680.0), 5.802e-6, 0.0005e-6);
  EXPECT_NEAR(beta.at(550.0), 13.558e-6, 0.0005e-6);
  EXPECT_NEAR(beta.at(440.0), 33.1e-6, 0.05e-6);
  EXPECT_NEAR(beta.at(1000.0), 1.24062e-6, 1e-18);
  // The lambda^-4 law: the ratio of two wavelengths' coefficients.
  EXPECT_NEAR(beta.at(440.0) / beta.at(680.0), std::pow(680.0 / 440.0, 4.0), 1e-12);
  EXPECT_EQ(p.rayleigh->density.type, DensityProfile::Type::kExponential);
  EXPECT_EQ(p.rayleigh->density.scale_height_m, 8000.0);
}

TEST(Params, EarthMie) {
  const AtmosphereParams p = earth_preset();
  ASSERT_TRUE(p.mie.has_value());
  const MieMedium& m = *p.mie;
  for (double lambda : {360.0, 550.0, 830.0}) {
    EXPECT_NEAR(m.extinction_per_m.at(lambda), 5.328e-3 / 1200.0, 1e-20);
    EXPECT_NEAR(m.scattering_per_m.at(lambda) / m.extinction_per_m.at(lambda), 0.9, 1e-12);
  }
  EXPECT_EQ(m.density.type, DensityProfile::Type::kExponential);
  EXPECT_EQ(m.density.scale_height_m, 1200.0);
  EXPECT_EQ(m.phase_model, MiePhaseModel::kHenyeyGreenstein);
  EXPECT_EQ(m.g, 0.8);
}

// 300 DU in a tent from 10 to 40 km peaking at 25 km. The tent's integral over
// altitude is its half width W (closed form), so the column is the peak number
// density (absorption / cross section) times W.
TEST(Params, EarthOzoneColumnIs300DobsonUnits) {
  const AtmosphereParams p = earth_preset();
  ASSERT_TRUE(p.ozone.has_value());
  const OzoneMedium& o = *p.ozone;
  ASSERT_EQ(o.density.type, DensityProfile::Type::kTent);
  EXPECT_EQ(o.density.center_m, 25000.0);
  EXPECT_EQ(o.density.half_width_m, 15000.0);
  EXPECT_EQ(density(o.density, 10000.0), 0.0);
  EXPECT_EQ(density(o.density, 25000.0), 1.0);
  EXPECT_EQ(density(o.density, 40000.0), 0.0);

  const SpectrumSpec& sigma = ozone_cross_section_m2();
  ASSERT_EQ(o.absorption_per_m.kind, SpectrumSpec::Kind::kTable);
  ASSERT_EQ(o.absorption_per_m.nm, sigma.nm);
  ASSERT_EQ(o.absorption_per_m.values.size(), sigma.values.size());
  for (size_t i = 0; i < sigma.values.size(); ++i) {
    const double peak_number_density = o.absorption_per_m.values[i] / sigma.values[i];  // m^-3
    const double column_du = peak_number_density * o.density.half_width_m / kDobsonUnitPerM2;
    EXPECT_NEAR(column_du, 300.0, 300.0 * 1e-12) << "at " << sigma.nm[i] << " nm";
  }

  // The same integral by the trapezoid rule on nodes that include the tent's three
  // kinks (10, 25 and 40 km), which is exact for a piecewise-linear function.
  double integral_m = 0.0;
  constexpr double kStep = 100.0;  // m
  for (double h = 0.0; h < 60000.0; h += kStep) {
    integral_m += 0.5 * kStep * (density(o.density, h) + density(o.density, h + kStep));
  }
  EXPECT_NEAR(integral_m, 15000.0, 1e-6);
  const double peak = o.absorption_per_m.values[0] / sigma.values[0];
  EXPECT_NEAR(peak * integral_m / kDobsonUnitPerM2, 300.0, 1e-9);
}

TEST(Params, EarthHazyHasTenTimesTheAerosolsHigherUp) {
  const AtmosphereParams earth = earth_preset();
  const AtmosphereParams hazy = earth_hazy_preset();
  ASSERT_TRUE(hazy.mie.has_value());
  EXPECT_NEAR(hazy.mie->extinction_per_m.at(550.0), 10.0 * earth.mie->extinction_per_m.at(550.0),
              1e-18);
  EXPECT_NEAR(hazy.mie->scattering_per_m.at(550.0), 10.0 * earth.mie->scattering_per_m.at(550.0),
              1e-18);
  EXPECT_EQ(hazy.mie->density.type, DensityProfile::Type::kExponential);
  EXPECT_EQ(hazy.mie->density.scale_height_m, 1600.0);
  EXPECT_EQ(hazy.mie->g, 0.7);  // documented in params.cpp and docs/parameters.md
  ASSERT_TRUE(hazy.rayleigh.has_value());
  EXPECT_EQ(hazy.rayleigh->scattering_per_m.at(550.0), earth.rayleigh->scattering_per_m.at(550.0));
  ASSERT_TRUE(hazy.ozone.has_value());
  EXPECT_EQ(hazy.ozone->absorption_per_m.values, earth.ozone->absorption_per_m.values);
  EXPECT_EQ(hazy.ground_albedo.at(550.0), 0.1);
}

TEST(Params, EarthRayleighOnlyHasNoAerosolsOrOzone) {
  const AtmosphereParams p = earth_rayleigh_only_preset();
  EXPECT_FALSE(p.mie.has_value());
  EXPECT_FALSE(p.ozone.has_value());
  ASSERT_TRUE(p.rayleigh.has_value());
  EXPECT_EQ(p.rayleigh->scattering_per_m.at(550.0),
            earth_preset().rayleigh->scattering_per_m.at(550.0));
  EXPECT_EQ(p.rayleigh->density.scale_height_m, 8000.0);
  EXPECT_EQ(p.bottom_radius_m, 6360e3);
  EXPECT_EQ(p.top_radius_m, 6420e3);
  EXPECT_EQ(p.ground_albedo.at(550.0), 0.1);
  EXPECT_EQ(p.sun_angular_radius_rad, 0.004675);
}

// --- Validation: every field, with its path, value and valid range --------------

TEST(Validate, Radii) {
  AtmosphereParams p = earth_preset();
  p.bottom_radius_m = kNaN;
  EXPECT_TRUE(HasProblem(p, {"bottom_radius_m = nan", "not a finite number", "[1000, 1e8] m"}));
  p.bottom_radius_m = kInf;
  EXPECT_TRUE(HasProblem(p, {"bottom_radius_m = inf", "[1000, 1e8] m"}));
  p.bottom_radius_m = 0.0;
  EXPECT_TRUE(HasProblem(p, {"bottom_radius_m = 0", "out of range", "[1000, 1e8] m"}));
  p.bottom_radius_m = -5.0;
  EXPECT_TRUE(HasProblem(p, {"bottom_radius_m = -5", "[1000, 1e8] m"}));

  p = earth_preset();
  p.top_radius_m = 6000e3;
  EXPECT_TRUE(
      HasProblem(p, {"top_radius_m = 6000000",
                     "[bottom_radius_m + 1, bottom_radius_m + 1e7] m = [6360001, 16360000] m"}));
  p.top_radius_m = p.bottom_radius_m;
  EXPECT_TRUE(
      HasProblem(p, {"top_radius_m = 6360000",
                     "[bottom_radius_m + 1, bottom_radius_m + 1e7] m = [6360001, 16360000] m"}));
  p.top_radius_m = kNaN;
  EXPECT_TRUE(
      HasProblem(p, {"top_radius_m = nan",
                     "[bottom_radius_m + 1, bottom_radius_m + 1e7] m = [6360001, 16360000] m"}));
  p.top_radius_m = kInf;
  EXPECT_TRUE(HasProblem(p, {"top_radius_m = inf", "not a finite number"}));
}

TEST(Validate, NegativeOrNonFiniteCoefficients) {
  AtmosphereParams p = earth_preset();
  p.rayleigh->scattering_per_m = SpectrumSpec::constant(-1e-6);
  EXPECT_TRUE(HasProblem(p, {"rayleigh.scattering_per_m = -1e-06", "[0, 1e7] m^-1"}));
  p.rayleigh->scattering_per_m = SpectrumSpec::constant(kNaN);
  EXPECT_TRUE(HasProblem(p, {"rayleigh.scattering_per_m = nan", "[0, 1e7] m^-1"}));

  p = earth_preset();
  p.mie->extinction_per_m = SpectrumSpec::constant(-2.0);
  EXPECT_TRUE(HasProblem(p, {"mie.extinction_per_m = -2", "[0, 1e7] m^-1"}));
  p = earth_preset();
  p.mie->scattering_per_m = SpectrumSpec::constant(-kInf);
  EXPECT_TRUE(HasProblem(p, {"mie.scattering_per_m = -inf", "not a finite number"}));

  p = earth_preset();
  p.ozone->absorption_per_m.values[3] = -1.0;
  EXPECT_TRUE(HasProblem(p, {"ozone.absorption_per_m.value[3] = -1", "[0, 1e7] m^-1"}));
  p.ozone->absorption_per_m.values[3] = kNaN;
  EXPECT_TRUE(HasProblem(p, {"ozone.absorption_per_m.value[3] = nan", "not a finite number"}));
}

TEST(Validate, PowerLaws) {
  AtmosphereParams p = earth_preset();
  p.rayleigh->scattering_per_m = SpectrumSpec::power_law(-1e-6, 1000.0, 4.0);
  EXPECT_TRUE(HasProblem(p, {"rayleigh.scattering_per_m.value = -1e-06", "[0, 1e7] m^-1"}));
  p.rayleigh->scattering_per_m = SpectrumSpec::power_law(1e-6, 0.0, 4.0);
  EXPECT_TRUE(HasProblem(p, {"rayleigh.scattering_per_m.at_nm = 0", "(0, inf) nm"}));
  p.rayleigh->scattering_per_m = SpectrumSpec::power_law(1e-6, -550.0, 4.0);
  EXPECT_TRUE(HasProblem(p, {"rayleigh.scattering_per_m.at_nm = -550", "(0, inf) nm"}));
  p.rayleigh->scattering_per_m = SpectrumSpec::power_law(1e-6, 550.0, kNaN);
  EXPECT_TRUE(
      HasProblem(p, {"rayleigh.scattering_per_m.angstrom_exponent = nan", "any finite number"}));
  // A power-law albedo must stay in [0, 1] over the whole 360-830 nm range.
  p = earth_preset();
  p.ground_albedo = SpectrumSpec::power_law(0.5, 550.0, 4.0);  // 2.7 at 360 nm
  EXPECT_TRUE(HasProblem(p, {"ground_albedo = 2.7", "at 360 nm", "[0, 1]"}));
  p.ground_albedo = SpectrumSpec::power_law(0.5, 550.0, -4.0);  // 2.6 at 830 nm
  EXPECT_TRUE(HasProblem(p, {"ground_albedo = 2.59", "at 830 nm", "[0, 1]"}));
  p.ground_albedo = SpectrumSpec::power_law(0.5, 550.0, 1.0);  // 0.76 at 360 nm
  EXPECT_TRUE(validate(p).ok()) << validate(p).message();
}

TEST(Validate, MieScatteringAboveExtinction) {
  AtmosphereParams p = earth_preset();
  p.mie->scattering_per_m = SpectrumSpec::constant(5e-6);  // extinction 4.44e-6
  EXPECT_TRUE(HasProblem(p, {"mie.scattering_per_m = 5e-06", "mie.extinction_per_m = 4.44e-06",
                             "[0, mie.extinction_per_m]"}));

  // Equal is allowed (no absorption).
  p.mie->scattering_per_m = p.mie->extinction_per_m;
  EXPECT_TRUE(validate(p).ok()) << validate(p).message();

  // A power law that exceeds a constant extinction only at short wavelengths.
  p.mie->scattering_per_m = SpectrumSpec::power_law(4e-6, 550.0, 1.3);
  EXPECT_TRUE(HasProblem(p, {"mie.scattering_per_m = ", "at 360 nm", "mie.extinction_per_m"}));

  // A spike between the 1 nm grid points is caught at the table's nodes.
  p.mie->scattering_per_m = SpectrumSpec::table({500.0, 500.5, 501.0}, {1e-6, 9e-6, 1e-6});
  EXPECT_TRUE(HasProblem(p, {"mie.scattering_per_m = 9e-06", "at 500.5 nm"}));

  // Two tables: their difference is linear between the union of their nodes.
  p.mie->extinction_per_m = SpectrumSpec::table({400.0, 700.0}, {4e-6, 4e-6});
  p.mie->scattering_per_m = SpectrumSpec::table({400.0, 700.0}, {3e-6, 3e-6});
  EXPECT_TRUE(validate(p).ok()) << validate(p).message();
  p.mie->extinction_per_m = SpectrumSpec::table({400.0, 700.0}, {4e-6, 2e-6});
  EXPECT_TRUE(HasProblem(p, {"mie.scattering_per_m = 3e-06", "mie.extinction_per_m"}));
}

TEST(Validate, PhaseFunction) {
  AtmosphereParams p = earth_preset();
  for (double g : {1.0, -1.0, 1.5, -2.0, 0.991, -0.991}) {
    p.mie->g = g;
    std::ostringstream value;
    value << "mie.phase.g = " << g;
    EXPECT_TRUE(HasProblem(p, {value.str(), "out of range", "[-0.99, 0.99]"}));
  }
  p.mie->g = kNaN;
  EXPECT_TRUE(HasProblem(p, {"mie.phase.g = nan", "[-0.99, 0.99]"}));
  for (double g : {0.99, -0.99}) {  // the envelope's edges (envelope.h)
    p.mie->g = g;
    EXPECT_TRUE(validate(p).ok()) << validate(p).message();
  }
  p.mie->g = -0.5;
  p.mie->phase_model = MiePhaseModel::kCornetteShanks;
  EXPECT_TRUE(validate(p).ok());
  p.mie->phase_model = static_cast<MiePhaseModel>(7);
  EXPECT_TRUE(HasProblem(p, {"mie.phase.model = 7", "henyey-greenstein, cornette-shanks"}));
}

TEST(Validate, Profiles) {
  AtmosphereParams p = earth_preset();
  p.rayleigh->density.scale_height_m = 0.0;
  EXPECT_TRUE(HasProblem(p, {"rayleigh.density.scale_height_m = 0", "[0.001, 1e10] m"}));
  p.rayleigh->density.scale_height_m = -8000.0;
  EXPECT_TRUE(HasProblem(p, {"rayleigh.density.scale_height_m = -8000", "[0.001, 1e10] m"}));
  p.rayleigh->density.scale_height_m = kNaN;
  EXPECT_TRUE(HasProblem(p, {"rayleigh.density.scale_height_m = nan", "[0.001, 1e10] m"}));

  p = earth_preset();
  p.ozone->density.half_width_m = 0.0;
  EXPECT_TRUE(HasProblem(p, {"ozone.density.half_width_m = 0", "[0.001, 1e10] m"}));
  p.ozone->density.half_width_m = -1.0;
  EXPECT_TRUE(HasProblem(p, {"ozone.density.half_width_m = -1", "[0.001, 1e10] m"}));
  p = earth_preset();
  p.ozone->density.center_m = kInf;
  EXPECT_TRUE(HasProblem(p, {"ozone.density.center_m = inf", "[-1e10, 1e10] m"}));

  // Fields a profile type does not use are not checked.
  p = earth_preset();
  p.mie->density = DensityProfile::constant();
  p.mie->density.scale_height_m = -1.0;
  EXPECT_TRUE(validate(p).ok()) << validate(p).message();
  p.mie->density = DensityProfile::tent(1000.0, 500.0);
  EXPECT_TRUE(validate(p).ok()) << validate(p).message();
  p.mie->density.half_width_m = 0.0;
  EXPECT_TRUE(HasProblem(p, {"mie.density.half_width_m = 0", "[0.001, 1e10] m"}));

  p = earth_preset();
  p.mie->density.type = static_cast<DensityProfile::Type>(9);
  EXPECT_TRUE(HasProblem(p, {"mie.density.type = 9", "exponential, tent, constant"}));
}

TEST(Validate, Tables) {
  AtmosphereParams p = earth_preset();
  p.ozone->absorption_per_m = SpectrumSpec::table({}, {});
  EXPECT_TRUE(HasProblem(p, {"ozone.absorption_per_m", "empty table", "at least 1 entry"}));

  p.ozone->absorption_per_m = SpectrumSpec::table({400.0, 500.0, 600.0}, {1.0, 2.0});
  EXPECT_TRUE(HasProblem(
      p, {"ozone.absorption_per_m: nm has 3 entries but value has 2", "the same number"}));
  p.ozone->absorption_per_m = SpectrumSpec::table({}, {1.0});
  EXPECT_TRUE(HasProblem(p, {"ozone.absorption_per_m: nm has 0 entries but value has 1"}));

  p.ozone->absorption_per_m = SpectrumSpec::table({400.0, 600.0, 500.0}, {1.0, 2.0, 3.0});
  EXPECT_TRUE(HasProblem(
      p, {"ozone.absorption_per_m.nm[2] = 500", "unsorted", "nm[1] = 600", "strictly increasing"}));
  p.ozone->absorption_per_m = SpectrumSpec::table({400.0, 500.0, 500.0}, {1.0, 2.0, 3.0});
  EXPECT_TRUE(HasProblem(
      p, {"ozone.absorption_per_m.nm[2] = 500", "duplicate wavelength", "strictly increasing"}));
  p.ozone->absorption_per_m = SpectrumSpec::table({0.0, 500.0}, {1.0, 2.0});
  EXPECT_TRUE(HasProblem(p, {"ozone.absorption_per_m.nm[0] = 0", "(0, inf) nm"}));
  p.ozone->absorption_per_m = SpectrumSpec::table({400.0, kNaN}, {1.0, 2.0});
  EXPECT_TRUE(HasProblem(p, {"ozone.absorption_per_m.nm[1] = nan", "not a finite number"}));

  // A one-entry table is a constant: valid.
  p.ozone->absorption_per_m = SpectrumSpec::table({550.0}, {1e-7});
  EXPECT_TRUE(validate(p).ok()) << validate(p).message();
}

TEST(Validate, GroundAlbedo) {
  AtmosphereParams p = earth_preset();
  p.ground_albedo = SpectrumSpec::constant(1.5);
  EXPECT_TRUE(HasProblem(p, {"ground_albedo = 1.5", "out of range", "[0, 1]"}));
  p.ground_albedo = SpectrumSpec::constant(-0.1);
  EXPECT_TRUE(HasProblem(p, {"ground_albedo = -0.1", "[0, 1]"}));
  p.ground_albedo = SpectrumSpec::table({400.0, 700.0}, {0.3, 1.2});
  EXPECT_TRUE(HasProblem(p, {"ground_albedo.value[1] = 1.2", "[0, 1]"}));
  p.ground_albedo = SpectrumSpec::constant(1.0);
  EXPECT_TRUE(validate(p).ok());
  p.ground_albedo = SpectrumSpec::constant(0.0);
  EXPECT_TRUE(validate(p).ok());
}

TEST(Validate, SolarIrradiance) {
  AtmosphereParams p = earth_preset();
  p.solar_irradiance.values[0] = -1.0;
  EXPECT_TRUE(HasProblem(p, {"solar_irradiance.value[0] = -1", "[0, 1e6] W m^-2 nm^-1"}));
  p.solar_irradiance = SpectrumSpec::constant(kInf);
  EXPECT_TRUE(HasProblem(p, {"solar_irradiance = inf", "[0, 1e6] W m^-2 nm^-1"}));
  p.solar_irradiance = SpectrumSpec::constant(1.8);
  EXPECT_TRUE(validate(p).ok());
}

TEST(Validate, SunAngularRadius) {
  AtmosphereParams p = earth_preset();
  for (double r : {0.0, -0.1, 0.99e-5, kPi / 2.0, 2.0}) {
    p.sun_angular_radius_rad = r;
    EXPECT_TRUE(HasProblem(p, {"sun_angular_radius_rad = ", "out of range", "[1e-5, pi/2) rad"}))
        << r;
  }
  p.sun_angular_radius_rad = kNaN;
  EXPECT_TRUE(HasProblem(p, {"sun_angular_radius_rad = nan", "[1e-5, pi/2) rad"}));
  p.sun_angular_radius_rad = 1.5;
  EXPECT_TRUE(validate(p).ok());
}

TEST(Validate, UnknownSpectrumKind) {
  AtmosphereParams p = earth_preset();
  p.rayleigh->scattering_per_m.kind = static_cast<SpectrumSpec::Kind>(5);
  EXPECT_TRUE(HasProblem(p, {"rayleigh.scattering_per_m", "unknown spectrum kind 5"}));
}

TEST(Validate, AbsentMediaAreNotChecked) {
  AtmosphereParams p = earth_preset();
  p.mie.reset();
  p.ozone.reset();
  p.rayleigh.reset();
  EXPECT_TRUE(validate(p).ok()) << validate(p).message();
}

TEST(Validate, CollectsEveryProblemOnePerLine) {
  AtmosphereParams p = earth_preset();
  p.bottom_radius_m = -1.0;                               // 1
  p.mie->g = 2.0;                                         // 2
  p.rayleigh->density.scale_height_m = 0.0;               // 3
  p.ozone->absorption_per_m.values[0] = -1.0;             // 4
  p.ozone->absorption_per_m.values[1] = -1.0;             // 5
  p.ground_albedo = SpectrumSpec::constant(2.0);          // 6
  p.sun_angular_radius_rad = 0.0;                         // 7
  p.solar_irradiance = SpectrumSpec::table({500.0}, {});  // 8
  EXPECT_EQ(problem_count(p), 8u) << validate(p).message();
  EXPECT_TRUE(HasProblem(p, {"bottom_radius_m = -1"}));
  EXPECT_TRUE(HasProblem(p, {"mie.phase.g = 2"}));
  EXPECT_TRUE(HasProblem(p, {"rayleigh.density.scale_height_m = 0"}));
  EXPECT_TRUE(HasProblem(p, {"ozone.absorption_per_m.value[0] = -1"}));
  EXPECT_TRUE(HasProblem(p, {"ozone.absorption_per_m.value[1] = -1"}));
  EXPECT_TRUE(HasProblem(p, {"ground_albedo = 2"}));
  EXPECT_TRUE(HasProblem(p, {"sun_angular_radius_rad = 0"}));
  EXPECT_TRUE(HasProblem(p, {"solar_irradiance: nm has 1 entries but value has 0"}));
}

// --- Validation of the fog section ---------------------------------------------

// One valid fog of each mode, every field away from its default.
FogParams linear_fog() {
  FogParams f;
  f.mode = FogMode::kLinear;
  f.start_m = 50.0;
  f.end_m = 2000.0;
  f.colour = {2500.0, 2600.0, 2800.0};
  f.distance = FogDistance::kRadial;
  return f;
}

FogParams exp_fog(FogMode mode) {
  FogParams f;
  f.mode = mode;
  f.density_per_m = 1e-3;
  f.colour = {2000.0, 2100.0, 2300.0};
  return f;
}

FogParams medium_fog() {
  FogParams f;
  f.mode = FogMode::kMedium;
  f.extinction_per_m = SpectrumSpec::constant(2e-3);
  f.albedo = SpectrumSpec::constant(0.9);
  f.g = 0.6;
  f.density = DensityProfile::exponential(100.0);
  f.ambient_radiance = SpectrumSpec::power_law(0.02, 550.0, 4.0);
  f.start_distance_m = 10.0;
  f.max_opacity = 0.95;
  return f;
}

AtmosphereParams with_fog(const FogParams& fog) {
  AtmosphereParams p = earth_preset();
  p.fog = fog;
  return p;
}

// validate() fails with exactly one problem, `line`.
::testing::AssertionResult HasOnlyProblem(const FogParams& fog, const std::string& line) {
  const Status status = validate(with_fog(fog));
  if (status.ok()) return ::testing::AssertionFailure() << "validate() accepted the fog";
  if (status.message() != line) {
    return ::testing::AssertionFailure()
           << "expected only\n  " << line << "\ngot\n  " << status.message();
  }
  return ::testing::AssertionSuccess();
}

TEST(ValidateFog, AValidFogOfEachModePasses) {
  FogParams homogeneous = medium_fog();
  homogeneous.density = DensityProfile::constant();
  for (const FogParams& fog : {linear_fog(), exp_fog(FogMode::kExp), exp_fog(FogMode::kExp2),
                               medium_fog(), homogeneous, FogParams()}) {
    const Status status = validate(with_fog(fog));
    EXPECT_TRUE(status.ok()) << static_cast<int>(fog.mode) << ": " << status.message();
  }
}

// The fields of the other modes are ignored, so they are not checked.
TEST(ValidateFog, OnlyTheFieldsOfTheSelectedModeAreChecked) {
  FogParams gl = linear_fog();
  gl.density_per_m = -1.0;
  gl.extinction_per_m = SpectrumSpec::constant(kNaN);
  gl.albedo = SpectrumSpec::constant(2.0);
  gl.g = 1.0;
  gl.density = DensityProfile::tent(0.0, 1.0);
  gl.ambient_radiance = SpectrumSpec::table({}, {});
  gl.start_distance_m = -1.0;
  gl.max_opacity = 2.0;
  EXPECT_TRUE(validate(with_fog(gl)).ok()) << validate(with_fog(gl)).message();
  gl.mode = FogMode::kExp2;
  gl.density_per_m = 1e-3;
  gl.start_m = gl.end_m = kNaN;
  EXPECT_TRUE(validate(with_fog(gl)).ok()) << validate(with_fog(gl)).message();

  FogParams medium = medium_fog();
  medium.start_m = medium.end_m = 5.0;
  medium.density_per_m = kNaN;
  medium.colour = {-1.0, kInf, kNaN};
  medium.distance = static_cast<FogDistance>(9);
  EXPECT_TRUE(validate(with_fog(medium)).ok()) << validate(with_fog(medium)).message();
}

TEST(ValidateFog, Mode) {
  FogParams f = exp_fog(FogMode::kExp);
  f.mode = static_cast<FogMode>(7);
  EXPECT_TRUE(
      HasOnlyProblem(f, "fog.mode = 7: unknown fog mode; valid: linear, exp, exp2, medium"));
}

TEST(ValidateFog, LinearEnds) {
  FogParams f = linear_fog();
  f.start_m = kNaN;
  EXPECT_TRUE(
      HasOnlyProblem(f, "fog.start_m = nan: not a finite number; valid range: [-1e10, 1e10] m"));
  f = linear_fog();
  f.end_m = -kInf;
  EXPECT_TRUE(
      HasOnlyProblem(f, "fog.end_m = -inf: not a finite number; valid range: [-1e10, 1e10] m"));
  f = linear_fog();
  f.end_m = f.start_m;
  EXPECT_TRUE(HasOnlyProblem(
      f,
      "fog.end_m = 50: equal to fog.start_m (a division by zero in the GL formula f = (end - c) / "
      "(end - start)); valid range: [-1e10, 1e10] m, other than fog.start_m = 50 as a float"));
  // Fog that thins with distance (end < start) and negative distances are what GL
  // allows.
  f.start_m = 100.0;
  f.end_m = -10.0;
  EXPECT_TRUE(validate(with_fog(f)).ok()) << validate(with_fog(f)).message();
}

TEST(ValidateFog, ExpDensity) {
  for (FogMode mode : {FogMode::kExp, FogMode::kExp2}) {
    FogParams f = exp_fog(mode);
    f.density_per_m = -1e-3;
    EXPECT_TRUE(
        HasOnlyProblem(f, "fog.density_per_m = -0.001: out of range; valid range: [0, 1e6] m^-1"));
    f.density_per_m = kInf;
    EXPECT_TRUE(HasOnlyProblem(
        f, "fog.density_per_m = inf: not a finite number; valid range: [0, 1e6] m^-1"));
    f.density_per_m = 0.0;  // no fog: f = 1
    EXPECT_TRUE(validate(with_fog(f)).ok()) << validate(with_fog(f)).message();
  }
}

TEST(ValidateFog, Colour) {
  for (const FogParams& fog : {linear_fog(), exp_fog(FogMode::kExp), exp_fog(FogMode::kExp2)}) {
    FogParams f = fog;
    f.colour.g = -0.5;
    EXPECT_TRUE(HasOnlyProblem(
        f, "fog.colour[1] = -0.5: out of range; valid range: [0, 1e12] cd m^-2 (linear sRGB)"));
    f = fog;
    f.colour.b = kNaN;
    EXPECT_TRUE(HasOnlyProblem(
        f,
        "fog.colour[2] = nan: not a finite number; valid range: [0, 1e12] cd m^-2 (linear sRGB)"));
    f = fog;
    f.colour = glm::dvec3(0.0);  // black fog
    EXPECT_TRUE(validate(with_fog(f)).ok()) << validate(with_fog(f)).message();
  }
}

TEST(ValidateFog, Distance) {
  FogParams f = linear_fog();
  f.distance = static_cast<FogDistance>(4);
  EXPECT_TRUE(
      HasOnlyProblem(f, "fog.distance = 4: unknown fog distance; valid: radial, eye-plane"));
  f.distance = FogDistance::kEyePlane;
  EXPECT_TRUE(validate(with_fog(f)).ok()) << validate(with_fog(f)).message();
}

TEST(ValidateFog, MediumExtinction) {
  FogParams f = medium_fog();
  f.extinction_per_m = SpectrumSpec::constant(-2e-3);
  EXPECT_TRUE(
      HasOnlyProblem(f, "fog.extinction_per_m = -0.002: out of range; valid range: [0, 1e7] m^-1"));
  f.extinction_per_m = SpectrumSpec::table({400.0, 700.0}, {1e-3, kNaN});
  EXPECT_TRUE(HasOnlyProblem(
      f, "fog.extinction_per_m.value[1] = nan: not a finite number; valid range: [0, 1e7] m^-1"));
  f.extinction_per_m = SpectrumSpec::constant(0.0);  // a fog that is not there
  EXPECT_TRUE(validate(with_fog(f)).ok()) << validate(with_fog(f)).message();
}

TEST(ValidateFog, MediumAlbedo) {
  FogParams f = medium_fog();
  f.albedo = SpectrumSpec::constant(1.25);
  EXPECT_TRUE(HasOnlyProblem(f, "fog.albedo = 1.25: out of range; valid range: [0, 1]"));
  f.albedo = SpectrumSpec::constant(-0.5);
  EXPECT_TRUE(HasOnlyProblem(f, "fog.albedo = -0.5: out of range; valid range: [0, 1]"));
  // 0.75 (lambda / 720 nm)^-1 is 1.5 at 360 nm.
  f.albedo = SpectrumSpec::power_law(0.75, 720.0, 1.0);
  EXPECT_TRUE(HasOnlyProblem(f,
                             "fog.albedo = 1.5 at 360 nm (power law): out of range; valid range: "
                             "[0, 1] at every wavelength in 360-830 nm"));
  for (double albedo : {0.0, 1.0}) {
    f.albedo = SpectrumSpec::constant(albedo);
    EXPECT_TRUE(validate(with_fog(f)).ok()) << validate(with_fog(f)).message();
  }
}

TEST(ValidateFog, MediumPhase) {
  FogParams f = medium_fog();
  f.g = 1.0;
  EXPECT_TRUE(HasOnlyProblem(f, "fog.phase.g = 1: out of range; valid range: [-0.99, 0.99]"));
  f.g = -1.0;
  EXPECT_TRUE(HasOnlyProblem(f, "fog.phase.g = -1: out of range; valid range: [-0.99, 0.99]"));
  f.g = kNaN;
  EXPECT_TRUE(
      HasOnlyProblem(f, "fog.phase.g = nan: not a finite number; valid range: [-0.99, 0.99]"));
  f.g = 0.995;
  EXPECT_TRUE(HasOnlyProblem(f, "fog.phase.g = 0.995: out of range; valid range: [-0.99, 0.99]"));
  f.g = -0.99;
  EXPECT_TRUE(validate(with_fog(f)).ok()) << validate(with_fog(f)).message();
}

TEST(ValidateFog, MediumDensity) {
  FogParams f = medium_fog();
  f.density = DensityProfile::tent(100.0, 50.0);
  EXPECT_TRUE(HasOnlyProblem(f,
                             "fog.density.type = tent: tent profiles are not supported for fog; "
                             "valid: constant, exponential"));
  f.density = DensityProfile::exponential(0.0);
  EXPECT_TRUE(HasOnlyProblem(
      f, "fog.density.scale_height_m = 0: out of range; valid range: [0.001, 1e10] m"));
  f.density = DensityProfile::exponential(kNaN);
  EXPECT_TRUE(HasOnlyProblem(
      f, "fog.density.scale_height_m = nan: not a finite number; valid range: [0.001, 1e10] m"));
  f.density.type = static_cast<DensityProfile::Type>(9);
  EXPECT_TRUE(HasOnlyProblem(f,
                             "fog.density.type = 9: unknown profile type; valid: constant, "
                             "exponential"));
  f.density = DensityProfile::constant();
  f.density.scale_height_m = -1.0;  // not used by a constant profile
  EXPECT_TRUE(validate(with_fog(f)).ok()) << validate(with_fog(f)).message();
}

TEST(ValidateFog, MediumAmbientRadiance) {
  FogParams f = medium_fog();
  f.ambient_radiance = SpectrumSpec::constant(-0.01);
  EXPECT_TRUE(HasOnlyProblem(
      f, "fog.ambient_radiance = -0.01: out of range; valid range: [0, 1e6] W m^-2 sr^-1 nm^-1"));
  f.ambient_radiance = SpectrumSpec::power_law(0.02, 0.0, 4.0);
  EXPECT_TRUE(
      HasOnlyProblem(f, "fog.ambient_radiance.at_nm = 0: out of range; valid range: (0, inf) nm"));
  f.ambient_radiance = SpectrumSpec::constant(0.0);
  EXPECT_TRUE(validate(with_fog(f)).ok()) << validate(with_fog(f)).message();
}

TEST(ValidateFog, MediumStartDistance) {
  FogParams f = medium_fog();
  f.start_distance_m = -1.0;
  EXPECT_TRUE(
      HasOnlyProblem(f, "fog.start_distance_m = -1: out of range; valid range: [0, 1e10] m"));
  f.start_distance_m = kInf;
  EXPECT_TRUE(HasOnlyProblem(
      f, "fog.start_distance_m = inf: not a finite number; valid range: [0, 1e10] m"));
  f.start_distance_m = 0.0;
  EXPECT_TRUE(validate(with_fog(f)).ok()) << validate(with_fog(f)).message();
}

TEST(ValidateFog, MediumMaxOpacity) {
  FogParams f = medium_fog();
  f.max_opacity = 1.5;
  EXPECT_TRUE(HasOnlyProblem(f, "fog.max_opacity = 1.5: out of range; valid range: [0, 1]"));
  f.max_opacity = -0.25;
  EXPECT_TRUE(HasOnlyProblem(f, "fog.max_opacity = -0.25: out of range; valid range: [0, 1]"));
  f.max_opacity = kNaN;
  EXPECT_TRUE(HasOnlyProblem(f, "fog.max_opacity = nan: not a finite number; valid range: [0, 1]"));
  for (double opacity : {0.0, 1.0}) {
    f.max_opacity = opacity;
    EXPECT_TRUE(validate(with_fog(f)).ok()) << validate(with_fog(f)).message();
  }
}

TEST(ValidateFog, CollectsEveryProblemOnePerLineWithTheAtmospheres) {
  AtmosphereParams p = with_fog(medium_fog());
  p.mie->g = 2.0;                                          // 1
  p.fog->extinction_per_m = SpectrumSpec::constant(-1.0);  // 2
  p.fog->albedo = SpectrumSpec::constant(2.0);             // 3
  p.fog->g = 1.0;                                          // 4
  p.fog->density = DensityProfile::tent(0.0, 1.0);         // 5
  p.fog->start_distance_m = -1.0;                          // 6
  p.fog->max_opacity = 2.0;                                // 7
  const Status status = validate(p);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(lines_of(status.message()),
            (std::vector<std::string>{
                "mie.phase.g = 2: out of range; valid range: [-0.99, 0.99]",
                "fog.extinction_per_m = -1: out of range; valid range: [0, 1e7] m^-1",
                "fog.albedo = 2: out of range; valid range: [0, 1]",
                "fog.phase.g = 1: out of range; valid range: [-0.99, 0.99]",
                "fog.density.type = tent: tent profiles are not supported for fog; valid: "
                "constant, exponential",
                "fog.start_distance_m = -1: out of range; valid range: [0, 1e10] m",
                "fog.max_opacity = 2: out of range; valid range: [0, 1]",
            }));
}

// --- Values that passed validation and gave non-finite results (issue 11) -----
// Each is rejected now, by a line that names the field, the value and the limit.

TEST(ValidateFinite, HugeSolarIrradiance) {
  AtmosphereParams p = earth_preset();
  p.solar_irradiance = SpectrumSpec::constant(1e308);
  EXPECT_TRUE(HasProblem(p, {"solar_irradiance = 1e+308: out of range; valid range: [0, 1e6] W "
                             "m^-2 nm^-1"}));
}

TEST(ValidateFinite, HugeOzoneTableEntry) {
  AtmosphereParams p = earth_preset();
  p.ozone->absorption_per_m.values[20] = 1e308;
  EXPECT_TRUE(HasProblem(
      p, {"ozone.absorption_per_m.value[20] = 1e+308: out of range; valid range: [0, 1e7] m^-1"}));
}

// (lambda / 1 nm)^200 overflows a double above ~35 nm: with a value of 1e-6 the
// coefficient is infinite, with 0 it is 0 x inf = NaN.
TEST(ValidateFinite, PowerLawWhoseFactorOverflows) {
  for (double value : {1e-6, 0.0}) {
    AtmosphereParams p = earth_preset();
    p.rayleigh->scattering_per_m = SpectrumSpec::power_law(value, 1.0, -200.0);
    EXPECT_TRUE(HasProblem(p, {"rayleigh.scattering_per_m.angstrom_exponent = -200",
                               "(360 nm / at_nm = 1 nm)^-angstrom_exponent = inf overflows",
                               "finite at every wavelength in 360-830 nm"}))
        << "value " << value;
    EXPECT_EQ(problem_count(p), 1u) << validate(p).message();
  }
  // A steep but finite power law is a coefficient like any other.
  AtmosphereParams p = earth_preset();
  p.rayleigh->scattering_per_m = SpectrumSpec::power_law(1e-5, 550.0, 45.0);  // 1.9e3 at 360
  EXPECT_TRUE(
      HasProblem(p, {"rayleigh.scattering_per_m = ", "at 360 nm", "an optical depth of up"}));
  p.rayleigh->scattering_per_m = SpectrumSpec::power_law(1e-5, 550.0, 20.0);  // 0.05 at 360
  EXPECT_TRUE(validate(p).ok()) << validate(p).message();
}

// The sun disk's radiance is the irradiance over 2 pi (1 - cos a), 0 in double
// below ~1e-8 rad (the GPU rendered NaN at 1e-30).
TEST(ValidateFinite, TinySun) {
  AtmosphereParams p = earth_preset();
  p.sun_angular_radius_rad = 1e-30;
  EXPECT_TRUE(HasProblem(
      p, {"sun_angular_radius_rad = 1e-30: out of range; valid range: [1e-5, pi/2) rad"}));
}

// A tent's half width and an exponential's scale height that a float holds as 0
// (0 / 0 at the tent's centre).
TEST(ValidateFinite, ProfileLengthsAFloatCannotHold) {
  AtmosphereParams p = earth_preset();
  p.ozone->density.half_width_m = 1e-300;
  EXPECT_TRUE(HasProblem(p, {"ozone.density.half_width_m = 1e-300", "[0.001, 1e10] m"}));
  p = earth_preset();
  p.rayleigh->density.scale_height_m = 1e300;
  EXPECT_TRUE(HasProblem(p, {"rayleigh.density.scale_height_m = 1e+300", "[0.001, 1e10] m"}));
}

TEST(ValidateFinite, AtmosphereThinnerThanTheFloatRadiiResolve) {
  AtmosphereParams p = earth_preset();
  p.bottom_radius_m = 1e8;
  p.top_radius_m = 1e8 + 1.0;
  EXPECT_TRUE(HasProblem(p, {"top_radius_m = 100000001: an atmosphere 1 m thick is 0 m thick in "
                             "single precision",
                             "a float's spacing at bottom_radius_m = 100000000 is 8 m",
                             "at least 24 m on this planet"}));
  // On Earth's radius the spacing is 0.5 m: a 1 m atmosphere is exact.
  p.bottom_radius_m = 6360e3;
  p.top_radius_m = 6360e3 + 1.0;
  EXPECT_TRUE(validate(p).ok()) << validate(p).message();
}

TEST(ValidateFinite, MaxDensityOfEachProfile) {
  EXPECT_EQ(max_density(DensityProfile::exponential(8000.0), 60e3), 1.0);
  EXPECT_EQ(max_density(DensityProfile::constant(), 60e3), 1.0);
  EXPECT_EQ(max_density(DensityProfile::tent(25e3, 15e3), 60e3), 1.0);
  EXPECT_EQ(max_density(DensityProfile::tent(25e3, 15e3), 20e3), 1.0 - 5e3 / 15e3);
  EXPECT_EQ(max_density(DensityProfile::tent(-10.0, 5.0), 60e3), 0.0);
  // A negative scale height grows toward the top (validate() rejects it).
  EXPECT_NEAR(max_density(DensityProfile::exponential(-1000.0), 2000.0), std::exp(2.0), 1e-12);
}

}  // namespace
}  // namespace atmosphere
