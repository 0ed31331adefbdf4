// The JSON parameter format: the three SPEC and PROFILE forms, the fog section
// (its three forms, also as a document of its own: fog_from_json,
// load_fog_file), defaults, every class of error (unknown key, wrong type,
// malformed text with line and column, missing required key, duplicate key,
// invalid value), the round trip, and the preset files and documentation example
// that must equal the presets. Hostile input (text_input.h's limits): nesting at
// any depth, files over the size limit and endless ones (/dev/zero, a FIFO),
// huge keys, values and numbers, whose messages stay short.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "atmosphere/params.h"
#include "atmosphere/spectral_data.h"
#include "atmosphere/text_input.h"
#include "support/message_lines.h"

namespace atmosphere {
namespace {

const std::string kSourceDir = ATMOSPHERE_SOURCE_DIR;

using testing::has_line;
using testing::has_line_with_all;
using testing::lines_of;

// Parsing fails and one line of the message holds every one of `parts`.
::testing::AssertionResult FailsWith(const std::string& json,
                                     const std::vector<std::string>& parts) {
  const Result<AtmosphereParams> r = params_from_json(json, "test.json");
  if (r.ok()) return ::testing::AssertionFailure() << "parsed:\n" << json;
  for (const auto& line : lines_of(r.message())) {
    if (line.rfind("test.json: ", 0) != 0) {
      return ::testing::AssertionFailure() << "line without the source name: " << line;
    }
  }
  return has_line_with_all(r.message(), parts);
}

AtmosphereParams Parse(const std::string& json) {
  Result<AtmosphereParams> r = params_from_json(json, "test.json");
  EXPECT_TRUE(r.ok()) << r.message() << "\n" << json;
  return r.ok() ? r.value() : AtmosphereParams();
}

// A document with the two required keys and `extra` members.
std::string Doc(const std::string& extra = "") {
  return R"({"bottom_radius_m": 6360000, "top_radius_m": 6420000)" +
         (extra.empty() ? std::string() : ", " + extra) + "}";
}

// --- Equality of parameters (the fields each kind uses) -------------------------

std::string DiffSpectrum(const std::string& path, const SpectrumSpec& a, const SpectrumSpec& b) {
  if (a.kind != b.kind) return path + ".kind";
  switch (a.kind) {
    case SpectrumSpec::Kind::kConstant:
      return a.value == b.value ? "" : path;
    case SpectrumSpec::Kind::kPowerLaw:
      if (a.value != b.value) return path + ".value";
      if (a.at_nm != b.at_nm) return path + ".at_nm";
      return a.exponent == b.exponent ? "" : path + ".angstrom_exponent";
    case SpectrumSpec::Kind::kTable:
      if (a.nm != b.nm) return path + ".nm";
      return a.values == b.values ? "" : path + ".value";
  }
  return path;
}

std::string DiffProfile(const std::string& path, const DensityProfile& a, const DensityProfile& b) {
  if (a.type != b.type) return path + ".type";
  switch (a.type) {
    case DensityProfile::Type::kExponential:
      return a.scale_height_m == b.scale_height_m ? "" : path + ".scale_height_m";
    case DensityProfile::Type::kTent:
      if (a.center_m != b.center_m) return path + ".center_m";
      return a.half_width_m == b.half_width_m ? "" : path + ".half_width_m";
    case DensityProfile::Type::kConstant:
      return "";
  }
  return path;
}

// The fields of the fog's mode (the others are not written).
std::string DiffFog(const FogParams& a, const FogParams& b) {
  if (a.mode != b.mode) return "fog.mode";
  if (a.mode == FogMode::kMedium) {
    std::string d = DiffSpectrum("fog.extinction_per_m", a.extinction_per_m, b.extinction_per_m);
    if (d.empty()) d = DiffSpectrum("fog.albedo", a.albedo, b.albedo);
    if (d.empty() && a.g != b.g) d = "fog.phase.g";
    if (d.empty()) d = DiffProfile("fog.density", a.density, b.density);
    if (d.empty()) d = DiffSpectrum("fog.ambient_radiance", a.ambient_radiance, b.ambient_radiance);
    if (d.empty() && a.start_distance_m != b.start_distance_m) d = "fog.start_distance_m";
    if (d.empty() && a.max_opacity != b.max_opacity) d = "fog.max_opacity";
    return d;
  }
  if (a.mode == FogMode::kLinear) {
    if (a.start_m != b.start_m) return "fog.start_m";
    if (a.end_m != b.end_m) return "fog.end_m";
  } else if (a.density_per_m != b.density_per_m) {
    return "fog.density_per_m";
  }
  if (a.colour != b.colour) return "fog.colour";
  return a.distance == b.distance ? "" : "fog.distance";
}

// The path of the first field in which `a` and `b` differ, or "".
std::string Diff(const AtmosphereParams& a, const AtmosphereParams& b) {
  std::string d;
  auto first = [&d](const std::string& next) {
    if (d.empty()) d = next;
  };
  if (a.bottom_radius_m != b.bottom_radius_m) first("bottom_radius_m");
  if (a.top_radius_m != b.top_radius_m) first("top_radius_m");
  if (a.rayleigh.has_value() != b.rayleigh.has_value()) {
    first("rayleigh");
  } else if (a.rayleigh) {
    first(DiffSpectrum("rayleigh.scattering_per_m", a.rayleigh->scattering_per_m,
                       b.rayleigh->scattering_per_m));
    first(DiffProfile("rayleigh.density", a.rayleigh->density, b.rayleigh->density));
  }
  if (a.mie.has_value() != b.mie.has_value()) {
    first("mie");
  } else if (a.mie) {
    first(DiffSpectrum("mie.scattering_per_m", a.mie->scattering_per_m, b.mie->scattering_per_m));
    first(DiffSpectrum("mie.extinction_per_m", a.mie->extinction_per_m, b.mie->extinction_per_m));
    first(DiffProfile("mie.density", a.mie->density, b.mie->density));
    if (a.mie->phase_model != b.mie->phase_model) first("mie.phase.model");
    if (a.mie->g != b.mie->g) first("mie.phase.g");
  }
  if (a.ozone.has_value() != b.ozone.has_value()) {
    first("ozone");
  } else if (a.ozone) {
    first(DiffSpectrum("ozone.absorption_per_m", a.ozone->absorption_per_m,
                       b.ozone->absorption_per_m));
    first(DiffProfile("ozone.density", a.ozone->density, b.ozone->density));
  }
  first(DiffSpectrum("ground_albedo", a.ground_albedo, b.ground_albedo));
  first(DiffSpectrum("solar_irradiance", a.solar_irradiance, b.solar_irradiance));
  if (a.sun_angular_radius_rad != b.sun_angular_radius_rad) first("sun_angular_radius_rad");
  if (a.fog.has_value() != b.fog.has_value()) {
    first("fog");
  } else if (a.fog) {
    first(DiffFog(*a.fog, *b.fog));
  }
  return d;
}

// --- Reading the forms ---------------------------------------------------------

TEST(ParamsJson, MinimalDocumentTakesTheDefaults) {
  const AtmosphereParams p = Parse(Doc());
  EXPECT_EQ(p.bottom_radius_m, 6360e3);
  EXPECT_EQ(p.top_radius_m, 6420e3);
  EXPECT_FALSE(p.rayleigh.has_value());
  EXPECT_FALSE(p.mie.has_value());
  EXPECT_FALSE(p.ozone.has_value());
  EXPECT_EQ(p.ground_albedo.kind, SpectrumSpec::Kind::kConstant);
  EXPECT_EQ(p.ground_albedo.value, 0.0);
  EXPECT_EQ(p.solar_irradiance.values, astm_g173_solar_irradiance().values);
  EXPECT_EQ(p.sun_angular_radius_rad, 0.004675);
  EXPECT_FALSE(p.fog.has_value());
}

TEST(ParamsJson, SpecNumber) {
  const AtmosphereParams p = Parse(Doc(R"("ground_albedo": 0.25, "solar_irradiance": 2)"));
  EXPECT_EQ(p.ground_albedo.kind, SpectrumSpec::Kind::kConstant);
  EXPECT_EQ(p.ground_albedo.value, 0.25);
  EXPECT_EQ(p.solar_irradiance.kind, SpectrumSpec::Kind::kConstant);
  EXPECT_EQ(p.solar_irradiance.value, 2.0);
}

TEST(ParamsJson, SpecPowerLaw) {
  const AtmosphereParams p = Parse(Doc(R"("rayleigh": {
      "scattering_per_m": {"at_nm": 550, "value": 1.3558e-5, "angstrom_exponent": 4},
      "density": {"type": "exponential", "scale_height_m": 8000}})"));
  ASSERT_TRUE(p.rayleigh.has_value());
  const SpectrumSpec& s = p.rayleigh->scattering_per_m;
  EXPECT_EQ(s.kind, SpectrumSpec::Kind::kPowerLaw);
  EXPECT_EQ(s.at_nm, 550.0);
  EXPECT_EQ(s.value, 1.3558e-5);
  EXPECT_EQ(s.exponent, 4.0);
  EXPECT_NEAR(s.at(440.0), 1.3558e-5 * std::pow(440.0 / 550.0, -4.0), 1e-18);
}

TEST(ParamsJson, SpecTable) {
  const AtmosphereParams p = Parse(Doc(R"("ground_albedo": {"nm": [400, 500, 700],
                                                            "value": [0.1, 0.2, 0.4]})"));
  EXPECT_EQ(p.ground_albedo.kind, SpectrumSpec::Kind::kTable);
  EXPECT_EQ(p.ground_albedo.nm, (std::vector<double>{400.0, 500.0, 700.0}));
  EXPECT_EQ(p.ground_albedo.values, (std::vector<double>{0.1, 0.2, 0.4}));
  EXPECT_NEAR(p.ground_albedo.at(600.0), 0.3, 1e-15);
  EXPECT_EQ(p.ground_albedo.at(300.0), 0.1);  // clamped outside
}

TEST(ParamsJson, ProfileForms) {
  const AtmosphereParams p = Parse(Doc(R"(
    "rayleigh": {"scattering_per_m": 1e-5, "density": {"type": "exponential", "scale_height_m": 8000}},
    "mie": {"scattering_per_m": 1e-6, "extinction_per_m": 2e-6, "density": {"type": "constant"},
            "phase": {"model": "cornette-shanks", "g": -0.3}},
    "ozone": {"absorption_per_m": 1e-7, "density": {"type": "tent", "center_m": 25000, "half_width_m": 15000}})"));
  ASSERT_TRUE(p.rayleigh && p.mie && p.ozone);
  EXPECT_EQ(p.rayleigh->density.type, DensityProfile::Type::kExponential);
  EXPECT_EQ(p.rayleigh->density.scale_height_m, 8000.0);
  EXPECT_EQ(p.mie->density.type, DensityProfile::Type::kConstant);
  EXPECT_EQ(p.mie->phase_model, MiePhaseModel::kCornetteShanks);
  EXPECT_EQ(p.mie->g, -0.3);
  EXPECT_EQ(p.mie->extinction_per_m.value, 2e-6);
  EXPECT_EQ(p.ozone->density.type, DensityProfile::Type::kTent);
  EXPECT_EQ(p.ozone->density.center_m, 25000.0);
  EXPECT_EQ(p.ozone->density.half_width_m, 15000.0);
}

TEST(ParamsJson, PhaseModelDefaultsToHenyeyGreenstein) {
  const AtmosphereParams p = Parse(Doc(R"("mie": {"scattering_per_m": 1e-6,
      "extinction_per_m": 2e-6, "density": {"type": "constant"}, "phase": {"g": 0.5}})"));
  ASSERT_TRUE(p.mie.has_value());
  EXPECT_EQ(p.mie->phase_model, MiePhaseModel::kHenyeyGreenstein);
  EXPECT_EQ(p.mie->g, 0.5);
}

// --- Errors --------------------------------------------------------------------

TEST(ParamsJsonErrors, UnknownKeyIsNamedWithItsPathAndTheValidKeys) {
  EXPECT_TRUE(FailsWith(Doc(R"("rayleigh": {"scattering_per_m": 1e-5,
                          "density": {"type": "exponential", "scale_heigth_m": 8000}})"),
                        {"rayleigh.density.scale_heigth_m: unknown key \"scale_heigth_m\"",
                         "did you mean \"scale_height_m\"?", "valid keys in rayleigh.density",
                         "\"type\", \"scale_height_m\""}));
  EXPECT_TRUE(FailsWith(
      Doc(R"("sun_angular_radius": 0.01)"),
      {"sun_angular_radius: unknown key", "valid keys in the top level", "\"bottom_radius_m\"",
       "\"sun_angular_radius_rad\"", "did you mean \"sun_angular_radius_rad\"?"}));
  EXPECT_TRUE(FailsWith(Doc(R"("mie": {"scattering_per_m": 1e-6, "extinction_per_m": 2e-6,
      "density": {"type": "constant"}, "phase": {"g": 0.5, "modle": "henyey-greenstein"}})"),
                        {"mie.phase.modle: unknown key", "\"model\", \"g\""}));
  EXPECT_TRUE(FailsWith(Doc(R"("ground_albedo": {"nm": [400], "value": [0.1], "at_nm": 5})"),
                        {"ground_albedo.at_nm: unknown key", "\"nm\", \"value\""}));
  EXPECT_TRUE(FailsWith(Doc(R"("ground_albedo": {"at_nm": 550, "value": 0.1, "exponent": 1})"),
                        {"ground_albedo.exponent: unknown key", "\"angstrom_exponent\""}));
  EXPECT_TRUE(FailsWith(Doc(R"("mie": {"scattering_per_m": 1e-6, "extinction_per_m": 2e-6,
      "density": {"type": "constant", "scale_height_m": 1200}, "phase": {"g": 0.5}})"),
                        {"mie.density.scale_height_m: unknown key", "a constant profile"}));
  EXPECT_TRUE(FailsWith(Doc(R"("clouds": {})"), {"clouds: unknown key \"clouds\""}));
}

TEST(ParamsJsonErrors, WrongTypeNamesThePathTheExpectedTypeAndWhatWasFound) {
  EXPECT_TRUE(FailsWith(R"({"bottom_radius_m": "6360000", "top_radius_m": 6420000})",
                        {"bottom_radius_m: expected a number, found a string (\"6360000\")"}));
  EXPECT_TRUE(
      FailsWith(Doc(R"("rayleigh": [1, 2])"), {"rayleigh: expected an object, found an array"}));
  EXPECT_TRUE(FailsWith(Doc(R"("mie": null)"), {"mie: expected an object, found null"}));
  EXPECT_TRUE(FailsWith(Doc(R"("ground_albedo": true)"),
                        {"ground_albedo: expected a spectrum", "boolean"}));
  EXPECT_TRUE(FailsWith(Doc(R"("ozone": {"absorption_per_m": {"nm": [400, "500"], "value": [1, 2]},
                                          "density": {"type": "constant"}})"),
                        {"ozone.absorption_per_m.nm[1]: expected a number, found a string"}));
  EXPECT_TRUE(FailsWith(Doc(R"("ground_albedo": {"nm": 400, "value": [0.1]})"),
                        {"ground_albedo.nm: expected an array of numbers, found a number"}));
  EXPECT_TRUE(FailsWith(Doc(R"("rayleigh": {"scattering_per_m": 1e-5,
                                            "density": {"type": 3}})"),
                        {"rayleigh.density.type: expected a string, found a number (3)"}));
  EXPECT_TRUE(FailsWith(Doc(R"("mie": {"scattering_per_m": 1e-6, "extinction_per_m": 2e-6,
      "density": {"type": "constant"}, "phase": {"g": "0.8"}})"),
                        {"mie.phase.g: expected a number, found a string"}));
  EXPECT_TRUE(FailsWith("[1, 2]", {"the top level: expected an object, found an array"}));
}

TEST(ParamsJsonErrors, UnknownEnumerationValues) {
  EXPECT_TRUE(FailsWith(Doc(R"("rayleigh": {"scattering_per_m": 1e-5,
                                            "density": {"type": "expo"}})"),
                        {"rayleigh.density.type: unknown profile type \"expo\"",
                         "\"exponential\", \"tent\", \"constant\""}));
  EXPECT_TRUE(FailsWith(Doc(R"("mie": {"scattering_per_m": 1e-6, "extinction_per_m": 2e-6,
      "density": {"type": "constant"}, "phase": {"model": "rayleigh", "g": 0.8}})"),
                        {"mie.phase.model: unknown phase model \"rayleigh\"",
                         "\"henyey-greenstein\", \"cornette-shanks\""}));
}

TEST(ParamsJsonErrors, MissingRequiredKeys) {
  EXPECT_TRUE(FailsWith(R"({"bottom_radius_m": 6360000})", {"top_radius_m: missing required key"}));
  EXPECT_TRUE(FailsWith("{}", {"bottom_radius_m: missing required key"}));
  EXPECT_TRUE(FailsWith(Doc(R"("mie": {"scattering_per_m": 1e-6, "density": {"type": "constant"},
                                       "phase": {"g": 0.8}})"),
                        {"mie.extinction_per_m: missing required key"}));
  EXPECT_TRUE(FailsWith(Doc(R"("mie": {"scattering_per_m": 1e-6, "extinction_per_m": 2e-6,
                                       "density": {"type": "constant"}, "phase": {}})"),
                        {"mie.phase.g: missing required key"}));
  EXPECT_TRUE(FailsWith(Doc(R"("ozone": {"absorption_per_m": 1e-7,
                                         "density": {"type": "tent", "center_m": 25000}})"),
                        {"ozone.density.half_width_m: missing required key", "a tent profile"}));
  EXPECT_TRUE(FailsWith(Doc(R"("rayleigh": {"scattering_per_m": 1e-5, "density": {}})"),
                        {"rayleigh.density.type: missing required key"}));
  EXPECT_TRUE(FailsWith(Doc(R"("rayleigh": {"scattering_per_m": {"at_nm": 550, "value": 1e-5},
                                            "density": {"type": "constant"}})"),
                        {"rayleigh.scattering_per_m.angstrom_exponent: missing required key"}));
  EXPECT_TRUE(FailsWith(Doc(R"("ground_albedo": {"nm": [400]})"),
                        {"ground_albedo.value: missing required key"}));
  EXPECT_TRUE(FailsWith(Doc(R"("rayleigh": {"density": {"type": "constant"}})"),
                        {"rayleigh.scattering_per_m: missing required key"}));
}

TEST(ParamsJsonErrors, DuplicateKey) {
  EXPECT_TRUE(FailsWith(Doc(R"("rayleigh": {"scattering_per_m": 1e-5,
      "density": {"type": "exponential", "scale_height_m": 8000, "scale_height_m": 9000}})"),
                        {"rayleigh.density.scale_height_m: duplicate key"}));
  EXPECT_TRUE(FailsWith(Doc(R"("ground_albedo": {"nm": [1, 2], "value": [0, 0]},
                               "ground_albedo": 0.1)"),
                        {"ground_albedo: duplicate key"}));
}

TEST(ParamsJsonErrors, MalformedJsonReportsLineAndColumn) {
  // The 'x' is the 8th character of line 3.
  EXPECT_TRUE(FailsWith("{\n  \"bottom_radius_m\": 6360000,\n  \"top\": x\n}",
                        {"malformed JSON at line 3, column 10", "invalid literal"}));
  EXPECT_TRUE(FailsWith("{\n  \"a\": 1,\n}", {"malformed JSON at line 3, column 1"}));
  EXPECT_TRUE(FailsWith("{\"a\": 1", {"malformed JSON at line 1, column 8", "end of input"}));
  EXPECT_TRUE(FailsWith("", {"malformed JSON at line 1, column 1"}));
  // Columns count characters, not bytes: "é" is two bytes in UTF-8.
  EXPECT_TRUE(FailsWith("{\"\xc3\xa9\": 1 2}", {"malformed JSON at line 1, column 9"}));
  EXPECT_TRUE(FailsWith("{\"bottom_radius_m\": 6360000}\n  }", {"line 2, column 3"}));
  EXPECT_TRUE(FailsWith("{\"bottom_radius_m\":\n  1e400}",
                        {"malformed JSON at line 2, column 3", "number overflow"}));
  EXPECT_TRUE(FailsWith("{\"bottom_radius_m\": NaN}", {"malformed JSON at line 1, column 21"}));
}

TEST(ParamsJsonErrors, ValuesAreValidatedAfterParsing) {
  EXPECT_TRUE(FailsWith(Doc(R"("mie": {"scattering_per_m": 1e-6, "extinction_per_m": 2e-6,
      "density": {"type": "constant"}, "phase": {"g": 1.5}})"),
                        {"mie.phase.g = 1.5", "[-0.99, 0.99]"}));
  EXPECT_TRUE(FailsWith(Doc(R"("ground_albedo": {"nm": [400, 500], "value": [0.1]})"),
                        {"ground_albedo: nm has 2 entries but value has 1"}));
  EXPECT_TRUE(FailsWith(Doc(R"("ground_albedo": {"nm": [], "value": []})"),
                        {"ground_albedo: empty table"}));
  EXPECT_TRUE(FailsWith(Doc(R"("ground_albedo": {"nm": [500, 400], "value": [0.1, 0.2]})"),
                        {"ground_albedo.nm[1] = 400", "unsorted"}));
  EXPECT_TRUE(
      FailsWith(R"({"bottom_radius_m": 6360000, "top_radius_m": 6000000})",
                {"top_radius_m = 6000000",
                 "[bottom_radius_m + 1, bottom_radius_m + 1e7] m = [6360001, 16360000] m"}));
  EXPECT_TRUE(FailsWith(Doc(R"("mie": {"scattering_per_m": 3e-6, "extinction_per_m": 2e-6,
      "density": {"type": "constant"}, "phase": {"g": 0.8}})"),
                        {"mie.scattering_per_m = 3e-06", "mie.extinction_per_m = 2e-06"}));
}

TEST(ParamsJsonErrors, EveryProblemIsReportedOnItsOwnLine) {
  const Result<AtmosphereParams> r = params_from_json(
      R"({"bottom_radius_m": "x", "top_radiu_m": 1, "mie": 3, "ground_albedo": [0.1]})", "f.json");
  ASSERT_FALSE(r.ok());
  const std::vector<std::string> lines = lines_of(r.message());
  EXPECT_EQ(lines.size(), 5u) << r.message();  // type, unknown, missing top, mie, albedo
  for (const auto& line : lines) EXPECT_EQ(line.rfind("f.json: ", 0), 0u) << line;
}

// --- The fog section -------------------------------------------------------------

// A fog of each mode and of each SPEC and PROFILE form it allows, with values
// that have no short decimal form.
std::vector<std::pair<std::string, FogParams>> EveryFog() {
  std::vector<std::pair<std::string, FogParams>> fogs;
  FogParams linear;
  linear.mode = FogMode::kLinear;
  linear.start_m = 1.0 / 3.0;
  linear.end_m = -1234.5678901234567;
  linear.colour = {0.1, 2.0 / 3.0, 3e5};
  linear.distance = FogDistance::kRadial;
  fogs.emplace_back("linear", linear);
  for (FogMode mode : {FogMode::kExp, FogMode::kExp2}) {
    FogParams exp;
    exp.mode = mode;
    exp.density_per_m = 1.0 / 7.0 * 1e-3;
    exp.colour = {1.0 / 3.0, 0.0, 1e-300};
    exp.distance = FogDistance::kEyePlane;
    fogs.emplace_back(mode == FogMode::kExp ? "exp" : "exp2", exp);
  }
  FogParams height;
  height.mode = FogMode::kMedium;
  height.extinction_per_m = SpectrumSpec::power_law(2e-3 / 3.0, 550.0, 1.0 / 3.0);
  height.albedo = SpectrumSpec::table({400.0, 550.5, 700.0}, {0.9, 1.0 / 7.0, 1.0});
  height.g = 0.6123456789012345;
  height.density = DensityProfile::exponential(100.0 / 3.0);
  height.ambient_radiance = SpectrumSpec::power_law(0.02, 550.0, 4.0);
  fogs.emplace_back("height", height);
  FogParams homogeneous;
  homogeneous.mode = FogMode::kMedium;
  homogeneous.extinction_per_m = SpectrumSpec::constant(3.912e-3);
  homogeneous.albedo = SpectrumSpec::constant(0.0);
  homogeneous.g = -0.25;
  homogeneous.density = DensityProfile::constant();
  homogeneous.ambient_radiance = SpectrumSpec::table({500.0}, {1.0 / 3.0});
  homogeneous.start_distance_m = 0.1;
  homogeneous.max_opacity = 1.0 - 1.0 / 3.0;
  fogs.emplace_back("homogeneous", homogeneous);
  fogs.emplace_back("default", FogParams());
  return fogs;
}

// A document with the required keys and this fog section.
std::string FogDoc(const std::string& fog) { return Doc("\"fog\": " + fog); }

// A fog of a valid document.
FogParams ParseFog(const std::string& fog) {
  const AtmosphereParams p = Parse(FogDoc(fog));
  EXPECT_TRUE(p.fog.has_value()) << fog;
  return p.fog.value_or(FogParams());
}

// Parsing fails and one line of the message is exactly "test.json: " + `line`.
::testing::AssertionResult FogFailsWith(const std::string& fog, const std::string& line) {
  const Result<AtmosphereParams> r = params_from_json(FogDoc(fog), "test.json");
  if (r.ok()) return ::testing::AssertionFailure() << "parsed:\n" << fog;
  return has_line(r.message(), "test.json: " + line);
}

TEST(FogJson, LinearForm) {
  const FogParams f = ParseFog(R"({"mode": "linear", "start_m": 50, "end_m": 2000,
                                   "colour": [2500, 2600, 2800], "distance": "radial"})");
  EXPECT_EQ(f.mode, FogMode::kLinear);
  EXPECT_EQ(f.start_m, 50.0);
  EXPECT_EQ(f.end_m, 2000.0);
  EXPECT_EQ(f.colour, glm::dvec3(2500.0, 2600.0, 2800.0));
  EXPECT_EQ(f.distance, FogDistance::kRadial);
}

TEST(FogJson, ExpAndExp2Forms) {
  const FogParams e = ParseFog(R"({"mode": "exp", "density_per_m": 0.001, "colour": [1, 2, 3],
                                   "distance": "eye-plane"})");
  EXPECT_EQ(e.mode, FogMode::kExp);
  EXPECT_EQ(e.density_per_m, 0.001);
  EXPECT_EQ(e.colour, glm::dvec3(1.0, 2.0, 3.0));
  EXPECT_EQ(e.distance, FogDistance::kEyePlane);
  const FogParams e2 = ParseFog(R"({"mode": "exp2", "density_per_m": 2e-4, "colour": [0, 0, 0],
                                    "distance": "radial"})");
  EXPECT_EQ(e2.mode, FogMode::kExp2);
  EXPECT_EQ(e2.density_per_m, 2e-4);
  EXPECT_EQ(e2.colour, glm::dvec3(0.0));
  EXPECT_EQ(e2.distance, FogDistance::kRadial);
}

TEST(FogJson, MediumForm) {
  const FogParams f = ParseFog(R"({"mode": "medium",
      "extinction_per_m": {"at_nm": 550, "value": 0.002, "angstrom_exponent": 0.5},
      "albedo": {"nm": [400, 700], "value": [0.8, 0.9]},
      "phase": {"model": "henyey-greenstein", "g": 0.6},
      "density": {"type": "exponential", "scale_height_m": 100},
      "ambient_radiance": 0.02, "start_distance_m": 15, "max_opacity": 0.95})");
  EXPECT_EQ(f.mode, FogMode::kMedium);
  EXPECT_EQ(f.extinction_per_m.kind, SpectrumSpec::Kind::kPowerLaw);
  EXPECT_EQ(f.extinction_per_m.value, 0.002);
  EXPECT_EQ(f.extinction_per_m.exponent, 0.5);
  EXPECT_EQ(f.albedo.kind, SpectrumSpec::Kind::kTable);
  EXPECT_EQ(f.albedo.values, (std::vector<double>{0.8, 0.9}));
  EXPECT_EQ(f.g, 0.6);
  EXPECT_EQ(f.density.type, DensityProfile::Type::kExponential);
  EXPECT_EQ(f.density.scale_height_m, 100.0);
  EXPECT_EQ(f.ambient_radiance.kind, SpectrumSpec::Kind::kConstant);
  EXPECT_EQ(f.ambient_radiance.value, 0.02);
  EXPECT_EQ(f.start_distance_m, 15.0);
  EXPECT_EQ(f.max_opacity, 0.95);
  const FogParams constant =
      ParseFog(R"({"mode": "medium", "extinction_per_m": 0.004, "density": {"type": "constant"}})");
  EXPECT_EQ(constant.density.type, DensityProfile::Type::kConstant);
}

TEST(FogJson, Defaults) {
  // GL modes: the eye-plane depth, as in GL.
  EXPECT_EQ(ParseFog(R"({"mode": "exp", "density_per_m": 0.001, "colour": [1, 1, 1]})").distance,
            FogDistance::kEyePlane);
  EXPECT_EQ(
      ParseFog(R"({"mode": "linear", "start_m": 0, "end_m": 1, "colour": [1, 1, 1]})").distance,
      FogDistance::kEyePlane);
  // Medium: albedo 1, Henyey-Greenstein g = 0, no ambient light, fog from the
  // camera on, all of it.
  const FogParams f =
      ParseFog(R"({"mode": "medium", "extinction_per_m": 0.002, "density": {"type": "constant"}})");
  EXPECT_EQ(f.albedo.kind, SpectrumSpec::Kind::kConstant);
  EXPECT_EQ(f.albedo.value, 1.0);
  EXPECT_EQ(f.g, 0.0);
  EXPECT_EQ(f.ambient_radiance.kind, SpectrumSpec::Kind::kConstant);
  EXPECT_EQ(f.ambient_radiance.value, 0.0);
  EXPECT_EQ(f.start_distance_m, 0.0);
  EXPECT_EQ(f.max_opacity, 1.0);
  // The phase model may be left out.
  EXPECT_EQ(ParseFog(R"({"mode": "medium", "extinction_per_m": 0.002,
                         "density": {"type": "constant"}, "phase": {"g": -0.3}})")
                .g,
            -0.3);
}

TEST(FogJsonErrors, UnknownKeyNamesTheModesValidKeys) {
  EXPECT_TRUE(FogFailsWith(
      R"({"mode": "linear", "start_m": 0, "end": 100, "colour": [1, 1, 1]})",
      "fog.end: unknown key \"end\" (did you mean \"end_m\"?); valid keys in fog (mode "
      "\"linear\"): \"mode\", \"start_m\", \"end_m\", \"colour\", \"distance\""));
  // A key of another mode.
  EXPECT_TRUE(FogFailsWith(
      R"({"mode": "linear", "start_m": 0, "end_m": 100, "colour": [1, 1, 1], "density_per_m": 1})",
      "fog.density_per_m: unknown key \"density_per_m\"; valid keys in fog (mode \"linear\"): "
      "\"mode\", \"start_m\", \"end_m\", \"colour\", \"distance\""));
  EXPECT_TRUE(FogFailsWith(
      R"({"mode": "exp", "density_per_m": 0.001, "color": [1, 1, 1]})",
      "fog.color: unknown key \"color\" (did you mean \"colour\"?); valid keys in fog (mode "
      "\"exp\"): \"mode\", \"density_per_m\", \"colour\", \"distance\""));
  EXPECT_TRUE(
      FogFailsWith(R"({"mode": "exp2", "density_per_m": 0.001, "colour": [1, 1, 1], "end_m": 5})",
                   "fog.end_m: unknown key \"end_m\"; valid keys in fog (mode \"exp2\"): \"mode\", "
                   "\"density_per_m\", \"colour\", \"distance\""));
  EXPECT_TRUE(FogFailsWith(
      R"({"mode": "medium", "extinction_per_m": 0.002, "density": {"type": "constant"},
          "max_opacty": 0.5})",
      "fog.max_opacty: unknown key \"max_opacty\" (did you mean \"max_opacity\"?); valid keys in "
      "fog (mode \"medium\"): \"mode\", \"extinction_per_m\", \"albedo\", \"phase\", \"density\", "
      "\"ambient_radiance\", \"start_distance_m\", \"max_opacity\""));
  EXPECT_TRUE(FogFailsWith(
      R"({"mode": "medium", "extinction_per_m": 0.002, "density": {"type": "constant"},
          "colour": [1, 1, 1]})",
      "fog.colour: unknown key \"colour\"; valid keys in fog (mode \"medium\"): \"mode\", "
      "\"extinction_per_m\", \"albedo\", \"phase\", \"density\", \"ambient_radiance\", "
      "\"start_distance_m\", \"max_opacity\""));
  EXPECT_TRUE(FogFailsWith(
      R"({"mode": "medium", "extinction_per_m": 0.002, "density": {"type": "constant"},
          "phase": {"g": 0.5, "modle": "henyey-greenstein"}})",
      "fog.phase.modle: unknown key \"modle\" (did you mean \"model\"?); valid keys in fog.phase "
      "(the fog phase function): \"model\", \"g\""));
  // Without a mode, every fog key is valid.
  EXPECT_TRUE(FogFailsWith(
      R"({"mdoe": "exp"})",
      "fog.mdoe: unknown key \"mdoe\" (did you mean \"mode\"?); valid keys in fog (a fog): "
      "\"mode\", \"start_m\", \"end_m\", \"colour\", \"distance\", \"density_per_m\", "
      "\"extinction_per_m\", \"albedo\", \"phase\", \"density\", \"ambient_radiance\", "
      "\"start_distance_m\", \"max_opacity\""));
}

TEST(FogJsonErrors, WrongTypes) {
  EXPECT_TRUE(FogFailsWith("[]", "fog: expected an object, found an array ([])"));
  EXPECT_TRUE(FogFailsWith("null", "fog: expected an object, found null"));
  EXPECT_TRUE(FogFailsWith(R"({"mode": 2})", "fog.mode: expected a string, found a number (2)"));
  EXPECT_TRUE(FogFailsWith(R"({"mode": "linear", "start_m": "0", "end_m": 1, "colour": [1, 1, 1]})",
                           "fog.start_m: expected a number, found a string (\"0\")"));
  EXPECT_TRUE(FogFailsWith(R"({"mode": "exp", "density_per_m": 0.001, "colour": "white"})",
                           "fog.colour: expected an array of 3 numbers [r, g, b], found a string "
                           "(\"white\")"));
  EXPECT_TRUE(FogFailsWith(R"({"mode": "exp", "density_per_m": 0.001, "colour": [1, "1", 1]})",
                           "fog.colour[1]: expected a number, found a string (\"1\")"));
  EXPECT_TRUE(FogFailsWith(
      R"({"mode": "exp", "density_per_m": 0.001, "colour": [1, 1, 1], "distance": true})",
      "fog.distance: expected a string, found a boolean (true)"));
  EXPECT_TRUE(FogFailsWith(
      R"({"mode": "medium", "extinction_per_m": [0.002], "density": {"type": "constant"}})",
      "fog.extinction_per_m: expected a spectrum: a number, {\"at_nm\", \"value\", "
      "\"angstrom_exponent\"} or {\"nm\", \"value\"}; found an array ([0.002])"));
  EXPECT_TRUE(FogFailsWith(
      R"({"mode": "medium", "extinction_per_m": 0.002, "density": {"type": "constant"},
          "phase": 0.5})",
      "fog.phase: expected an object, found a number (0.5)"));
  EXPECT_TRUE(FogFailsWith(
      R"({"mode": "medium", "extinction_per_m": 0.002, "density": {"type": "constant"},
          "max_opacity": "1"})",
      "fog.max_opacity: expected a number, found a string (\"1\")"));
}

TEST(FogJsonErrors, MissingModeOrRequiredKeys) {
  EXPECT_TRUE(FogFailsWith(R"({"density_per_m": 0.001, "colour": [1, 1, 1]})",
                           "fog.mode: missing required key (a fog needs it)"));
  EXPECT_TRUE(FogFailsWith(R"({"mode": "linear", "end_m": 1, "colour": [1, 1, 1]})",
                           "fog.start_m: missing required key (mode \"linear\" needs it)"));
  EXPECT_TRUE(FogFailsWith(R"({"mode": "linear", "start_m": 0, "colour": [1, 1, 1]})",
                           "fog.end_m: missing required key (mode \"linear\" needs it)"));
  EXPECT_TRUE(FogFailsWith(R"({"mode": "exp2", "colour": [1, 1, 1]})",
                           "fog.density_per_m: missing required key (mode \"exp2\" needs it)"));
  EXPECT_TRUE(FogFailsWith(R"({"mode": "exp", "density_per_m": 0.001})",
                           "fog.colour: missing required key (mode \"exp\" needs it)"));
  EXPECT_TRUE(
      FogFailsWith(R"({"mode": "medium", "density": {"type": "constant"}})",
                   "fog.extinction_per_m: missing required key (mode \"medium\" needs it)"));
  EXPECT_TRUE(FogFailsWith(R"({"mode": "medium", "extinction_per_m": 0.002})",
                           "fog.density: missing required key (mode \"medium\" needs it)"));
  EXPECT_TRUE(FogFailsWith(R"({"mode": "medium", "extinction_per_m": 0.002,
                               "density": {"type": "constant"}, "phase": {}})",
                           "fog.phase.g: missing required key (the fog phase function needs it)"));
  EXPECT_TRUE(FogFailsWith(R"({"mode": "medium", "extinction_per_m": 0.002,
                               "density": {"type": "exponential"}})",
                           "fog.density.scale_height_m: missing required key (an exponential "
                           "profile needs it)"));
}

TEST(FogJsonErrors, UnknownNames) {
  EXPECT_TRUE(FogFailsWith(R"({"mode": "exponential", "density_per_m": 0.001})",
                           "fog.mode: unknown fog mode \"exponential\"; valid modes: \"linear\", "
                           "\"exp\", \"exp2\", \"medium\""));
  EXPECT_TRUE(FogFailsWith(
      R"({"mode": "exp", "density_per_m": 0.001, "colour": [1, 1, 1], "distance": "eye_plane"})",
      "fog.distance: unknown fog distance \"eye_plane\"; valid distances: \"radial\", "
      "\"eye-plane\""));
  EXPECT_TRUE(FogFailsWith(R"({"mode": "medium", "extinction_per_m": 0.002,
                               "density": {"type": "constant"},
                               "phase": {"model": "cornette-shanks", "g": 0.5}})",
                           "fog.phase.model: unsupported phase model \"cornette-shanks\" for fog; "
                           "valid models: \"henyey-greenstein\""));
  EXPECT_TRUE(FogFailsWith(R"({"mode": "medium", "extinction_per_m": 0.002,
                               "density": {"type": "ramp"}})",
                           "fog.density.type: unknown profile type \"ramp\"; valid types: "
                           "\"exponential\", \"tent\", \"constant\""));
}

TEST(FogJsonErrors, ColourOfTheWrongLength) {
  EXPECT_TRUE(FogFailsWith(R"({"mode": "exp", "density_per_m": 0.001, "colour": [1, 1]})",
                           "fog.colour: expected an array of 3 numbers [r, g, b], found an array "
                           "of 2 ([1,1])"));
  EXPECT_TRUE(FogFailsWith(R"({"mode": "exp", "density_per_m": 0.001, "colour": [1, 1, 1, 1]})",
                           "fog.colour: expected an array of 3 numbers [r, g, b], found an array "
                           "of 4 ([1,1,1,1])"));
  EXPECT_TRUE(FogFailsWith(R"({"mode": "exp", "density_per_m": 0.001, "colour": []})",
                           "fog.colour: expected an array of 3 numbers [r, g, b], found an array "
                           "of 0 ([])"));
}

TEST(FogJsonErrors, TentProfile) {
  EXPECT_TRUE(FogFailsWith(R"({"mode": "medium", "extinction_per_m": 0.002,
          "density": {"type": "tent", "center_m": 100, "half_width_m": 50}})",
                           "fog.density.type = tent: tent profiles are not supported for fog; "
                           "valid: constant, exponential"));
}

TEST(FogJsonErrors, ValuesAreValidatedAfterParsing) {
  EXPECT_TRUE(FogFailsWith(
      R"({"mode": "linear", "start_m": 100, "end_m": 100, "colour": [1, 1, 1]})",
      "fog.end_m = 100: equal to fog.start_m (a division by zero in the GL formula f = (end - c) "
      "/ (end - start)); valid range: [-1e10, 1e10] m, other than fog.start_m = 100 as a float"));
  EXPECT_TRUE(FogFailsWith(R"({"mode": "exp", "density_per_m": 0.001, "colour": [1, -1, 1]})",
                           "fog.colour[1] = -1: out of range; valid range: [0, 1e12] cd m^-2 "
                           "(linear sRGB)"));
  EXPECT_TRUE(FogFailsWith(R"({"mode": "medium", "extinction_per_m": 0.002,
                               "density": {"type": "constant"}, "phase": {"g": 1}})",
                           "fog.phase.g = 1: out of range; valid range: [-0.99, 0.99]"));
}

TEST(FogJsonErrors, DuplicateKey) {
  EXPECT_TRUE(FogFailsWith(R"({"mode": "exp", "mode": "exp2", "density_per_m": 0.001,
                               "colour": [1, 1, 1]})",
                           "fog.mode: duplicate key (each key may appear once per object)"));
}

// Every problem of a fog section on its own line, with the atmosphere's.
TEST(FogJsonErrors, EveryProblemIsReportedOnItsOwnLine) {
  const Result<AtmosphereParams> r = params_from_json(
      R"({"bottom_radius_m": 6360000, "top_radius_m": 6420000, "ground_albedo": "x",
          "fog": {"mode": "linear", "start": 0, "end_m": "1", "colour": [1, 1]}})",
      "f.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(lines_of(r.message()),
            (std::vector<std::string>{
                "f.json: ground_albedo: expected a spectrum: a number, {\"at_nm\", \"value\", "
                "\"angstrom_exponent\"} or {\"nm\", \"value\"}; found a string (\"x\")",
                "f.json: fog.start: unknown key \"start\" (did you mean \"start_m\"?); valid keys "
                "in fog (mode \"linear\"): \"mode\", \"start_m\", \"end_m\", \"colour\", "
                "\"distance\"",
                "f.json: fog.start_m: missing required key (mode \"linear\" needs it)",
                "f.json: fog.end_m: expected a number, found a string (\"1\")",
                "f.json: fog.colour: expected an array of 3 numbers [r, g, b], found an array of "
                "2 ([1,1])",
            }));
}

// --- fog_from_json and load_fog_file ---------------------------------------------

TEST(FogFromJson, ReadsOneFogObject) {
  const Result<FogParams> f = fog_from_json(
      R"({"mode": "exp2", "density_per_m": 0.0008, "colour": [3000, 3000, 3000]})", "f.json");
  ASSERT_TRUE(f.ok()) << f.message();
  EXPECT_EQ(f->mode, FogMode::kExp2);
  EXPECT_EQ(f->density_per_m, 0.0008);
  EXPECT_EQ(f->colour, glm::dvec3(3000.0));
  EXPECT_EQ(f->distance, FogDistance::kEyePlane);
}

// Paths start with "fog." in every class of message, as in a parameter file.
TEST(FogFromJson, MessagePathsStartWithFog) {
  auto fails_with = [](const std::string& json, const std::string& line) {
    const Result<FogParams> r = fog_from_json(json, "f.json");
    if (r.ok()) return ::testing::AssertionFailure() << "parsed:\n" << json;
    return has_line(r.message(), line);
  };
  EXPECT_TRUE(fails_with("[1, 2]", "f.json: fog: expected an object, found an array ([1,2])"));
  EXPECT_TRUE(fails_with(R"({"mode": "exp", "density_per_m": 0.001, "colour": [1, 1, 1],
                             "start_m": 0})",
                         "f.json: fog.start_m: unknown key \"start_m\"; valid keys in fog (mode "
                         "\"exp\"): \"mode\", \"density_per_m\", \"colour\", \"distance\""));
  EXPECT_TRUE(fails_with(R"({"density_per_m": 0.001})",
                         "f.json: fog.mode: missing required key (a fog needs it)"));
  EXPECT_TRUE(fails_with(R"({"mode": "exp", "density_per_m": -1, "colour": [1, 1, 1]})",
                         "f.json: fog.density_per_m = -1: out of range; valid range: [0, 1e6] "
                         "m^-1"));
  EXPECT_TRUE(fails_with(R"({"mode": "medium", "extinction_per_m": 0.002,
      "density": {"type": "exponential", "scale_height_m": 100, "scale_height_m": 200}})",
                         "f.json: fog.density.scale_height_m: duplicate key (each key may appear "
                         "once per object)"));
  EXPECT_TRUE(fails_with("{\"mode\": \"exp\",\n \"density_per_m\": x}",
                         "f.json: malformed JSON at line 2, column 19: syntax error while parsing "
                         "value - invalid literal; last read: '\"density_per_m\": x'"));
  // A parameter file is not a fog file.
  EXPECT_TRUE(fails_with(Doc(),
                         "f.json: fog.bottom_radius_m: unknown key \"bottom_radius_m\"; "
                         "valid keys in fog (a fog): \"mode\", \"start_m\", \"end_m\", "
                         "\"colour\", \"distance\", \"density_per_m\", "
                         "\"extinction_per_m\", \"albedo\", \"phase\", \"density\", "
                         "\"ambient_radiance\", \"start_distance_m\", \"max_opacity\""));
  // The default source name.
  const Result<FogParams> r = fog_from_json(R"({"mode": "fast"})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.message(),
            "fog: fog.mode: unknown fog mode \"fast\"; valid modes: \"linear\", \"exp\", "
            "\"exp2\", \"medium\"");
}

// The "fog" value of a parameter file, read on its own, is the same fog.
TEST(FogFromJson, ReadsTheFogSectionOfAParameterFile) {
  for (const auto& [name, fog] : EveryFog()) {
    AtmosphereParams p = earth_preset();
    p.fog = fog;
    const std::string section = nlohmann::ordered_json::parse(params_to_json(p)).at("fog").dump(2);
    const Result<FogParams> back = fog_from_json(section, name);
    ASSERT_TRUE(back.ok()) << name << ": " << back.message() << "\n" << section;
    EXPECT_EQ(DiffFog(fog, *back), "") << name << "\n" << section;
  }
}

// --- Round trip and files -------------------------------------------------------

AtmosphereParams EveryKind() {
  AtmosphereParams p = earth_preset();
  p.mie->phase_model = MiePhaseModel::kCornetteShanks;
  p.mie->g = -0.123456789012345;
  p.mie->density = DensityProfile::constant();
  p.mie->extinction_per_m = SpectrumSpec::power_law(1.0 / 3.0, 500.0, 1.3);
  p.mie->scattering_per_m = SpectrumSpec::power_law(0.1, 500.0, 1.3);
  p.rayleigh->density = DensityProfile::tent(1234.5, 0.1);
  p.ground_albedo = SpectrumSpec::table({400.0, 550.5, 700.0}, {0.1, 1.0 / 7.0, 0.3});
  p.solar_irradiance = SpectrumSpec::constant(1.8);
  p.sun_angular_radius_rad = 0.01;
  p.bottom_radius_m = 3389.5e3;
  p.top_radius_m = 3389.5e3 + 10.0 / 3.0;
  return p;
}

TEST(ParamsJsonRoundTrip, PresetsAndEveryKindSurviveExactly) {
  std::vector<std::pair<std::string, AtmosphereParams>> cases;
  for (const auto& name : preset_names()) cases.emplace_back(name, *preset(name));
  cases.emplace_back("every kind", EveryKind());
  cases.emplace_back("empty", AtmosphereParams());
  for (const auto& [name, fog] : EveryFog()) {
    AtmosphereParams p = EveryKind();
    p.fog = fog;
    cases.emplace_back("fog " + name, p);
  }
  for (const auto& [name, params] : cases) {
    ASSERT_TRUE(validate(params).ok()) << name << ": " << validate(params).message();
    const std::string json = params_to_json(params);
    const Result<AtmosphereParams> back = params_from_json(json, name);
    ASSERT_TRUE(back.ok()) << name << ": " << back.message() << "\n" << json;
    EXPECT_EQ(Diff(params, *back), "") << name << "\n" << json;
    EXPECT_EQ(params_to_json(*back), json) << name;
  }
}

TEST(ParamsJsonRoundTrip, OutputIsReadableJson) {
  const std::string json = params_to_json(earth_preset());
  EXPECT_EQ(json.rfind("{\n  \"bottom_radius_m\": 6360000.0,\n  \"top_radius_m\": 6420000.0,", 0),
            0u)
      << json;
  EXPECT_NE(json.find("\"type\": \"exponential\""), std::string::npos);
  EXPECT_NE(json.find("\"model\": \"henyey-greenstein\""), std::string::npos);
  for (const auto& line : lines_of(json)) EXPECT_LE(line.size(), 100u) << line;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// presets/NAME.json are params_to_json(preset(NAME)). To regenerate them after a
// preset changes, run this test with ATMOSPHERE_UPDATE_PRESETS=1.
TEST(ParamsJsonFiles, PresetFilesEqualThePresets) {
  const bool update = std::getenv("ATMOSPHERE_UPDATE_PRESETS") != nullptr;
  for (const auto& name : preset_names()) {
    const std::string path = kSourceDir + "/presets/" + name + ".json";
    const AtmosphereParams expected = *preset(name);
    if (update) {
      std::ofstream out(path, std::ios::binary);
      out << params_to_json(expected);
      ASSERT_TRUE(out.good()) << path;
    }
    const Result<AtmosphereParams> loaded = load_params_file(path);
    ASSERT_TRUE(loaded.ok()) << loaded.message();
    EXPECT_EQ(Diff(expected, *loaded), "")
        << path << " differs from the preset; regenerate with ATMOSPHERE_UPDATE_PRESETS=1";
    EXPECT_EQ(ReadFile(path), params_to_json(expected))
        << path << " is not params_to_json's output; regenerate with ATMOSPHERE_UPDATE_PRESETS=1";
  }
}

// The full example in docs/parameters.md (the ```json block after the heading
// "## Full example") is the earth preset.
TEST(ParamsJsonFiles, DocumentationExampleIsTheEarthPreset) {
  const std::string doc = ReadFile(kSourceDir + "/docs/parameters.md");
  const size_t heading = doc.find("\n## Full example");
  ASSERT_NE(heading, std::string::npos) << "no \"## Full example\" in docs/parameters.md";
  const std::string fence = "```json\n";
  const size_t start = doc.find(fence, heading);
  ASSERT_NE(start, std::string::npos) << "no ```json block after \"## Full example\"";
  const size_t end = doc.find("```", start + fence.size());
  ASSERT_NE(end, std::string::npos);
  const std::string example = doc.substr(start + fence.size(), end - start - fence.size());
  const Result<AtmosphereParams> p = params_from_json(example, "docs/parameters.md");
  ASSERT_TRUE(p.ok()) << p.message();
  EXPECT_EQ(Diff(earth_preset(), *p), "");
}

TEST(ParamsJsonFiles, UnreadableFileIsAClearError) {
  const std::string missing = kSourceDir + "/presets/no-such-preset.json";
  const Result<AtmosphereParams> r = load_params_file(missing);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.message().find("cannot read parameter file \"" + missing + "\""), std::string::npos)
      << r.message();
  EXPECT_NE(r.message().find("No such file"), std::string::npos) << r.message();

  const Result<AtmosphereParams> dir = load_params_file(kSourceDir + "/presets");
  ASSERT_FALSE(dir.ok());
  EXPECT_NE(dir.message().find("is a directory"), std::string::npos) << dir.message();
}

// presets/fog/*.json: each holds one fog object (what --fog-params takes).
TEST(ParamsJsonFiles, FogPresetFilesLoad) {
  const std::string dir = kSourceDir + "/presets/fog";
  const std::vector<std::pair<std::string, FogMode>> expected = {
      {"linear", FogMode::kLinear},
      {"exp", FogMode::kExp},
      {"exp2", FogMode::kExp2},
      {"height-fog", FogMode::kMedium},
      {"homogeneous-fog", FogMode::kMedium}};
  std::set<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    files.insert(entry.path().filename().string());
    const Result<FogParams> fog = load_fog_file(entry.path().string());
    EXPECT_TRUE(fog.ok()) << fog.message();
  }
  std::set<std::string> expected_files;
  for (const auto& [name, mode] : expected) {
    expected_files.insert(name + ".json");
    const Result<FogParams> fog = load_fog_file(dir + "/" + name + ".json");
    ASSERT_TRUE(fog.ok()) << fog.message();
    EXPECT_EQ(fog->mode, mode) << name;
  }
  EXPECT_EQ(files, expected_files);

  const FogParams height = *load_fog_file(dir + "/height-fog.json");
  EXPECT_EQ(height.density.type, DensityProfile::Type::kExponential);
  EXPECT_GT(fog_max_extinction_per_m(height), 0.0);
  const FogParams homogeneous = *load_fog_file(dir + "/homogeneous-fog.json");
  EXPECT_EQ(homogeneous.density.type, DensityProfile::Type::kConstant);
  EXPECT_GT(homogeneous.start_distance_m, 0.0);
  EXPECT_LT(homogeneous.max_opacity, 1.0);
}

TEST(ParamsJsonFiles, UnreadableFogFileIsTheSameClearError) {
  const std::string missing = kSourceDir + "/presets/fog/no-such-fog.json";
  const Result<FogParams> r = load_fog_file(missing);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.message(),
            "cannot read parameter file \"" + missing + "\": No such file or directory");
  EXPECT_EQ(r.message(), load_params_file(missing).message());

  const std::string dir = kSourceDir + "/presets/fog";
  const Result<FogParams> d = load_fog_file(dir);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.message(), "cannot read parameter file \"" + dir + "\": it is a directory");
  EXPECT_EQ(d.message(), load_params_file(dir).message());
}

TEST(ParamsJsonFiles, ErrorsInAFogFileNameTheFile) {
  const std::string dir = ATMOSPHERE_TEST_OUTPUT_DIR;
  std::string command = "mkdir -p '" + dir + "'";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const std::string path = dir + "/params_json_bad_fog.json";
  {
    std::ofstream out(path);
    out << "{\n  \"mode\": \"medium\",\n  \"extinction_per_m\": 0.002,\n"
           "  \"density\": {\"type\": \"constant\"},\n  \"max_opacity\": 2\n}\n";
  }
  const Result<FogParams> r = load_fog_file(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.message(), path + ": fog.max_opacity = 2: out of range; valid range: [0, 1]");
}

TEST(ParamsJsonFiles, ErrorsInAFileNameTheFile) {
  const std::string dir = ATMOSPHERE_TEST_OUTPUT_DIR;
  std::string command = "mkdir -p '" + dir + "'";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const std::string path = dir + "/params_json_bad.json";
  {
    std::ofstream out(path);
    out << "{\n  \"bottom_radius_m\": 6360000,\n  \"top_radius_m\": 6420000,\n"
           "  \"sun_angular_radius_rad\": 2\n}\n";
  }
  const Result<AtmosphereParams> r = load_params_file(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.message().rfind(path + ": sun_angular_radius_rad = 2", 0), 0u) << r.message();
}

// --- Hostile input ---------------------------------------------------------------

std::string preset_text(const std::string& name) {
  std::ifstream in(kSourceDir + "/presets/" + name, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// earth.json with the value of "bottom_radius_m" replaced by `value`.
std::string earth_with_radius(const std::string& value) {
  std::string text = preset_text("earth.json");
  const std::string key = "\"bottom_radius_m\": ";
  const size_t at = text.find(key);
  const size_t end = text.find(',', at);
  return text.substr(0, at + key.size()) + value + text.substr(end);
}

// earth.json with one more top-level key.
std::string earth_with_key(const std::string& key) {
  std::string text = preset_text("earth.json");
  return "{\"" + key + "\": 1," + text.substr(text.find('{') + 1);
}

std::string nested_array(size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

size_t longest_line(const std::string& message) {
  size_t longest = 0;
  for (const auto& line : lines_of(message)) longest = std::max(longest, line.size());
  return longest;
}

// The message of parsing `text` (which must fail); prints the time it took (no
// timed assertion: the work is linear by construction).
std::string params_error(const std::string& text, const std::string& what) {
  const auto start = std::chrono::steady_clock::now();
  const Result<AtmosphereParams> r = params_from_json(text, "test.json");
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << what << " (" << text.size() << " bytes): " << s << " s\n";
  EXPECT_FALSE(r.ok()) << what;
  return r.ok() ? std::string() : r.message();
}

TEST(ParamsJsonHostile, NestingDeeperThanTheLimitIsAnErrorAtAnyDepth) {
  const std::string limit =
      "nested too deeply (limit " + std::to_string(kMaxJsonNestingDepth) + ")";
  for (size_t depth : {size_t{10000}, size_t{1000000}}) {
    const std::string text = earth_with_radius(nested_array(depth));
    const std::string message = params_error(text, std::to_string(depth) + " deep");
    // The top-level object is the first level: the array opened at level
    // limit + 1 is the (limit)th '[' on line 2, after `  "bottom_radius_m": `.
    const std::string column = std::to_string(22 + kMaxJsonNestingDepth - 1);
    EXPECT_EQ(message, "test.json: arrays and objects " + limit + " at line 2, column " + column)
        << message.substr(0, 300);

    const Status syntax = check_json_syntax(text, "spec.json");
    EXPECT_NE(syntax.message().find(limit), std::string::npos) << syntax.message().substr(0, 300);

    const std::string fog = "{\"mode\": \"exp\", \"density_per_m\": " + nested_array(depth) +
                            ", \"colour\": [1, 1, 1]}";
    const Result<FogParams> f = fog_from_json(fog, "fog.json");
    ASSERT_FALSE(f.ok());
    EXPECT_NE(f.message().find(limit), std::string::npos) << f.message().substr(0, 300);
  }
}

TEST(ParamsJsonHostile, NestingAtTheLimitIsAccepted) {
  // The top-level array is level 1.
  const size_t limit = static_cast<size_t>(kMaxJsonNestingDepth);
  EXPECT_TRUE(check_json_syntax(nested_array(limit), "a.json").ok());
  EXPECT_FALSE(check_json_syntax(nested_array(limit + 1), "a.json").ok());
  // Strings are skipped when the place is located: a bracket in a key (and an
  // escaped quote) does not count.
  std::string objects = "{\"k[\\\"\": ";
  for (size_t i = 1; i < limit; ++i) objects += "{\"a\": ";
  objects += "{}" + std::string(limit, '}');
  const Status s = check_json_syntax(objects, "o.json");
  ASSERT_FALSE(s.ok());  // limit + 1 levels of objects
  // The top object, then limit - 1 of `{"a": ` (6 characters) after
  // `{"k[\"": ` (9): the last `{}` opens level limit + 1.
  EXPECT_EQ(s.message(), "o.json: arrays and objects nested too deeply (limit " +
                             std::to_string(limit) + ") at line 1, column " +
                             std::to_string(10 + 6 * (limit - 1)));
}

TEST(ParamsJsonHostile, HugeUnknownKeyIsQuotedShortAndNotCompared) {
  const std::string short_message = params_error(earth_with_key("x"), "short unknown key");
  const std::string key(10 << 20, 'k');
  const std::string message = params_error(earth_with_key(key), "10 MB unknown key");
  // The key appears twice (its path and the quote), each an excerpt at most
  // kMaxExcerptChars long where "x" was 1.
  EXPECT_LE(longest_line(message), longest_line(short_message) + 2 * (kMaxExcerptChars - 1));
  EXPECT_TRUE(has_line_with_all(message, {"unknown key \"" + excerpt(key) + "\"", "valid keys"}));
  EXPECT_EQ(message.find("did you mean"), std::string::npos);
  // A typo still gets its suggestion.
  EXPECT_NE(params_error(earth_with_key("bottom_radius"), "typo").find("did you mean"),
            std::string::npos);
}

TEST(ParamsJsonHostile, HugeValuesAreQuotedShort) {
  // A 4 MB top-level array, a 10 MB string where a number belongs, a 10 MB
  // profile type, a 10 MB string with a control character at its end (the
  // parser's "last read" quote), and a number of a million digits.
  std::string array = "[0";
  while (array.size() < (4u << 20)) array += ",0";
  array += "]";
  const std::string big(10 << 20, 'v');
  std::string profile = preset_text("earth.json");
  const std::string exponential = "\"exponential\"";
  profile.replace(profile.find(exponential), exponential.size(), "\"" + big + "\"");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"a 4 MB top-level array", array},
      {"a 10 MB string for a number", earth_with_radius("\"" + big + "\"")},
      {"a 10 MB profile type", profile},
      {"a 10 MB string with a control character", earth_with_radius("\"" + big + "\n\"")},
      {"a million-digit integer", earth_with_radius(std::string(1000000, '7'))},
  };
  for (const auto& [what, text] : cases) {
    const std::string message = params_error(text, what);
    // The longest fixed text of these lines is under 250 characters (the
    // profile types' list); the source, one path and one excerpt come on top.
    EXPECT_LE(longest_line(message), 250 + kMaxExcerptChars)
        << what << ": " << message.substr(0, 400);
    EXPECT_LE(message.size(), 1000u) << what;
  }
}

TEST(ParamsJsonHostile, ExcerptsAreShortAndValuesStayCompact) {
  EXPECT_EQ(excerpt("short"), "short");
  const std::string long_text(1000, 'a');
  EXPECT_EQ(excerpt(long_text), std::string(kMaxExcerptChars - 3, 'a') + "...");
  EXPECT_EQ(excerpt(std::string(kMaxExcerptChars, 'b')), std::string(kMaxExcerptChars, 'b'));
  // A code point is never split; control characters are escaped.
  std::string accents;
  for (int i = 0; i < 100; ++i) accents += "\xc3\xa9";  // U+00E9
  const std::string cut = excerpt(accents);
  EXPECT_EQ(cut.size(), 2 * (kMaxExcerptChars - 3) + 3);
  EXPECT_EQ(excerpt("a\nb\x01"), "a\\nb\\u0001");
  // Small values as nlohmann writes them; a large one cut without being written.
  const nlohmann::ordered_json small = nlohmann::ordered_json::parse(R"({"a": [1, 2.5, "x\n"]})");
  EXPECT_EQ(json_excerpt(small), small.dump());
  nlohmann::json big = nlohmann::json::array();
  for (int i = 0; i < 100000; ++i) big.push_back(i);
  EXPECT_EQ(json_excerpt(big), big.dump().substr(0, kMaxExcerptChars - 3) + "...");
}

// A scratch file under the test output directory.
std::string scratch_path(const std::string& name) {
  const std::string dir = std::string(ATMOSPHERE_TEST_OUTPUT_DIR) + "/params_json_hostile";
  std::filesystem::create_directories(dir);
  return dir + "/" + name;
}

const std::string kLimitText =
    "larger than the limit of 16 MiB (16777216 bytes) for a parameter file";

TEST(ParamsJsonHostile, FileOverTheSizeLimitIsRefused) {
  ASSERT_EQ(kMaxParameterFileBytes, size_t{16} << 20);
  const std::string text = preset_text("earth.json");
  const std::string at_limit = scratch_path("at_limit.json");
  {
    std::ofstream out(at_limit, std::ios::binary);
    out << text << std::string(kMaxParameterFileBytes - text.size(), ' ');
  }
  const Result<AtmosphereParams> ok = load_params_file(at_limit);
  EXPECT_TRUE(ok.ok()) << ok.message();
  const std::string over = scratch_path("over_limit.json");
  {
    std::ofstream out(over, std::ios::binary);
    out << text << std::string(kMaxParameterFileBytes + 1 - text.size(), ' ');
  }
  const Result<AtmosphereParams> r = load_params_file(over);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.message(), "cannot read parameter file \"" + over + "\": " + kLimitText +
                             " (it has 16777217 bytes)");
  const Result<FogParams> f = load_fog_file(over);
  ASSERT_FALSE(f.ok());
  EXPECT_EQ(f.message(), r.message());
}

TEST(ParamsJsonHostile, EndlessFilesAreReadUpToTheLimit) {
  // /dev/zero has no end: the read stops after the limit.
  const Result<AtmosphereParams> zero = load_params_file("/dev/zero");
  ASSERT_FALSE(zero.ok());
  EXPECT_NE(
      zero.message().find("cannot read parameter file \"/dev/zero\": " + kLimitText + " (read "),
      std::string::npos)
      << zero.message();
  EXPECT_NE(zero.message().find("bytes before stopping)"), std::string::npos) << zero.message();

  // A FIFO fed more than the limit by a writer that would go on: the reader
  // stops, the writer sees the pipe closed.
  const std::string fifo = scratch_path("endless.fifo");
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::signal(SIGPIPE, SIG_IGN);
  size_t written = 0;
  std::thread writer([&] {
    FILE* f = std::fopen(fifo.c_str(), "wb");
    if (f == nullptr) return;
    const std::string chunk(1 << 16, ' ');
    while (written < 4 * kMaxParameterFileBytes &&
           std::fwrite(chunk.data(), 1, chunk.size(), f) == chunk.size()) {
      written += chunk.size();
    }
    std::fclose(f);
  });
  const Result<AtmosphereParams> r = load_params_file(fifo);
  writer.join();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.message().find(kLimitText + " (read "), std::string::npos) << r.message();
  EXPECT_LT(written, 2 * kMaxParameterFileBytes);  // the writer was stopped, not drained

  // A FIFO with a valid document is read to its end.
  std::thread small_writer([&] {
    std::ofstream out(fifo, std::ios::binary);
    out << preset_text("earth.json");
  });
  const Result<AtmosphereParams> p = load_params_file(fifo);
  small_writer.join();
  EXPECT_TRUE(p.ok()) << p.message();
  std::filesystem::remove(fifo);
}

TEST(ParamsJsonHostile, PermissionDeniedKeepsItsMessage) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads a file without permissions";
  const std::string path = scratch_path("unreadable.json");
  { std::ofstream(path) << preset_text("earth.json"); }
  ::chmod(path.c_str(), 0);
  const Result<AtmosphereParams> r = load_params_file(path);
  ::chmod(path.c_str(), 0600);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.message(), "cannot read parameter file \"" + path + "\": Permission denied");
}

}  // namespace
}  // namespace atmosphere
