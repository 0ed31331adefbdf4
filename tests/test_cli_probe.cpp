// `atmosphere-render probe`: one JSON object with every key, arrays of matching
// lengths, transmittance = exp(-optical depth), a zenith transmittance that
// matches the closed form, the segment to a scene point (--distance) and its
// composite, and exit code 2 for bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "atmosphere/colour.h"
#include "support/run_command.h"

namespace {

namespace fs = std::filesystem;
using atmosphere_test::CommandResult;
using atmosphere_test::shell_quote;
using nlohmann::json;

const std::string kExe = ATMOSPHERE_RENDER_EXE;

class CliProbe : public ::testing::Test {
 protected:
  void SetUp() override {
    if (kExe.empty()) GTEST_SKIP() << "atmosphere-render is not built";
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = (fs::path(ATMOSPHERE_TEST_OUTPUT_DIR) / "cli_probe" / info->name()).string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }

  CommandResult probe(const std::string& args) {
    return atmosphere_test::run_command(shell_quote(kExe) + " probe " + args, dir_ + ".scratch");
  }

  // Runs a probe that must succeed and returns its parsed output.
  json probe_json(const std::string& args) {
    const CommandResult r = probe(args);
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
    json j = json::parse(r.out, nullptr, /*allow_exceptions=*/false);
    EXPECT_FALSE(j.is_discarded()) << "not JSON:\n" << r.out;
    return j;
  }

  std::string dir_;
};

const char* const kArrayKeys[] = {"wavelengths_nm", "optical_depth", "transmittance", "radiance"};

void expect_well_formed(const json& j, size_t wavelengths) {
  ASSERT_TRUE(j.is_object());
  for (const char* key : kArrayKeys) {
    ASSERT_TRUE(j.contains(key)) << key;
    ASSERT_TRUE(j[key].is_array()) << key;
    EXPECT_EQ(j[key].size(), wavelengths) << key;
    for (const json& v : j[key]) ASSERT_TRUE(v.is_number()) << key << ": " << v;
  }
  for (const char* key : {"xyz", "srgb_linear"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    ASSERT_TRUE(j[key].is_array()) << key;
    ASSERT_EQ(j[key].size(), 3u) << key;
    for (const json& v : j[key]) ASSERT_TRUE(v.is_number()) << key;
  }
  ASSERT_TRUE(j.contains("luminance_cd_m2") && j["luminance_cd_m2"].is_number());
  ASSERT_TRUE(j.contains("meets_ground") && j["meets_ground"].is_boolean());

  for (size_t i = 0; i < wavelengths; ++i) {
    const double tau = j["optical_depth"][i];
    const double t = j["transmittance"][i];
    EXPECT_GE(tau, 0.0);
    // The JSON carries doubles to round-trip precision.
    EXPECT_NEAR(t, std::exp(-tau), 1e-14 * std::max(1.0, t)) << "at index " << i;
    EXPECT_GE(double(j["radiance"][i]), 0.0);
  }
  // Luminance is Y, and linear sRGB has the same luminance.
  const double y = j["luminance_cd_m2"];
  EXPECT_DOUBLE_EQ(y, double(j["xyz"][1]));
  const glm::dvec3 rgb(j["srgb_linear"][0], j["srgb_linear"][1], j["srgb_linear"][2]);
  EXPECT_NEAR(atmosphere::luminance_of_linear_srgb(rgb), y, 1e-6 * std::max(1.0, y));
}

TEST_F(CliProbe, ThreeWavelengthsGiveEveryKey) {
  const json j = probe_json("--wavelengths 400,550,700 --view-zenith 45 --sun-zenith 60");
  expect_well_formed(j, 3);
  EXPECT_EQ(j["wavelengths_nm"], json::array({400.0, 550.0, 700.0}));
  EXPECT_FALSE(bool(j["meets_ground"]));
  // A daylit sky: thousands of cd m^-2, bluer than it is red.
  EXPECT_GT(double(j["luminance_cd_m2"]), 100.0);
  EXPECT_GT(double(j["radiance"][0]), double(j["radiance"][2]));
  // Without --distance there is no scene point.
  for (const char* key :
       {"aerial_transmittance", "aerial_inscatter", "composited_srgb_linear", "fog_factor"}) {
    EXPECT_FALSE(j.contains(key)) << key;
  }
}

// The keys --distance adds, checked like the others.
void expect_scene_keys(const json& j, size_t wavelengths) {
  for (const char* key : {"aerial_transmittance", "aerial_inscatter"}) {
    ASSERT_TRUE(j.contains(key) && j[key].is_array()) << key;
    ASSERT_EQ(j[key].size(), wavelengths) << key;
    for (const json& v : j[key]) ASSERT_TRUE(v.is_number()) << key << ": " << v;
  }
  ASSERT_TRUE(j.contains("composited_srgb_linear") && j["composited_srgb_linear"].is_array());
  ASSERT_EQ(j["composited_srgb_linear"].size(), 3u);
  for (const json& v : j["composited_srgb_linear"]) ASSERT_TRUE(v.is_number());
  // No GL fog in these atmospheres, so no fog factor.
  EXPECT_FALSE(j.contains("fog_factor"));
}

glm::dvec3 rgb_of(const json& v) { return {double(v[0]), double(v[1]), double(v[2])}; }

// T C + S from the printed spectra, as colour.h defines both. The doubles
// round-trip through the JSON exactly and the arithmetic is the same; 1e-12
// relative allows for a compiler that contracts it differently.
glm::dvec3 expected_composite(const json& j, const glm::dvec3& colour) {
  const std::vector<double> nm = j["wavelengths_nm"];
  const std::vector<glm::dvec3> xyz = atmosphere::spectrum_to_xyz_weights(nm);
  const glm::dvec3 t = atmosphere::transmittance_to_linear_srgb(
      atmosphere::transmittance_to_linear_srgb_weights(xyz),
      j["aerial_transmittance"].get<std::vector<double>>());
  const glm::dvec3 s = atmosphere::xyz_to_linear_srgb(
      atmosphere::spectrum_to_xyz(xyz, j["aerial_inscatter"].get<std::vector<double>>()));
  return t * colour + s;
}

void expect_rgb_near(const glm::dvec3& actual, const glm::dvec3& expected) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(actual[c], expected[c], 1e-12 * std::max(1.0, std::abs(expected[c]))) << c;
  }
}

TEST_F(CliProbe, ADistanceAddsTheSegmentToTheScenePoint) {
  const std::string ray = "--wavelengths 450,550,650 --view-zenith 88 --sun-zenith 60";
  const json j = probe_json(ray + " --distance 5000 --scene-colour 100,80,60");
  expect_well_formed(j, 3);
  expect_scene_keys(j, 3);
  // The existing keys keep their meaning: the whole ray, as without --distance.
  const json sky = probe_json(ray);
  for (const char* key : kArrayKeys) EXPECT_EQ(j[key], sky[key]) << key;
  EXPECT_EQ(j["srgb_linear"], sky["srgb_linear"]);
  for (size_t i = 0; i < 3; ++i) {
    // 5 km of a ray that goes on through the atmosphere: more transmittance
    // and less in-scattering than the whole ray (its first part, attenuated by
    // nothing after it), all of it positive.
    const double t = j["aerial_transmittance"][i], l = j["aerial_inscatter"][i];
    EXPECT_GT(t, double(j["transmittance"][i]));
    EXPECT_LT(t, 1.0);
    EXPECT_GT(l, 0.0);
    EXPECT_LT(l, double(j["radiance"][i]));
  }
  expect_rgb_near(rgb_of(j["composited_srgb_linear"]),
                  expected_composite(j, glm::dvec3(100.0, 80.0, 60.0)));
}

TEST_F(CliProbe, ASceneAtDistanceZeroIsItsOwnColour) {
  const json j = probe_json("--wavelengths 450,550,650 --distance 0 --scene-colour 100,80,60");
  expect_scene_keys(j, 3);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(double(j["aerial_transmittance"][i]), 1.0);
    EXPECT_EQ(double(j["aerial_inscatter"][i]), 0.0);
  }
  // T = 1 acts on sRGB as 1 (the weights of each channel sum to 1, to rounding).
  expect_rgb_near(rgb_of(j["composited_srgb_linear"]), glm::dvec3(100.0, 80.0, 60.0));
}

TEST_F(CliProbe, TheSceneColourDefaultsToBlack) {
  const json j = probe_json("--wavelengths 450,550,650 --view-zenith 80 --distance 2000");
  expect_scene_keys(j, 3);
  // Black seen through the air is the air's own light.
  expect_rgb_near(rgb_of(j["composited_srgb_linear"]), expected_composite(j, glm::dvec3(0.0)));
}

TEST_F(CliProbe, ADistanceBeyondTheGroundIsClippedThere) {
  // Looking down from 1 km, a scene point 1000 km away lies under the ground:
  // the segment is the view ray's air, the lit ground excluded.
  const json j = probe_json(
      "--altitude 1000 --view-zenith 120 --wavelengths 450,550,650 --distance 1e6 "
      "--scene-colour 5,5,5");
  expect_scene_keys(j, 3);
  EXPECT_TRUE(bool(j["meets_ground"]));
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(double(j["aerial_transmittance"][i]), double(j["transmittance"][i]));
    EXPECT_LT(double(j["aerial_inscatter"][i]), double(j["radiance"][i]));
  }
}

TEST_F(CliProbe, DefaultIsTheReferences48Wavelengths) {
  const json j = probe_json("");
  expect_well_formed(j, 48);
  EXPECT_DOUBLE_EQ(double(j["wavelengths_nm"][0]), 360.0);
  EXPECT_DOUBLE_EQ(double(j["wavelengths_nm"][47]), 830.0);
}

TEST_F(CliProbe, ZenithTransmittanceAt550nm) {
  // Rayleigh only: tau = beta H (1 - exp(-(top - bottom) / H)) with
  // beta = 1.24062e-6 (0.55)^-4 /m, H = 8 km, 60 km of atmosphere.
  const double beta = 1.24062e-6 * std::pow(0.55, -4.0);
  const double tau = beta * 8000.0 * (1.0 - std::exp(-60000.0 / 8000.0));
  const json rayleigh =
      probe_json("--preset earth-rayleigh-only --altitude 0 --view-zenith 0 --wavelengths 550");
  expect_well_formed(rayleigh, 1);
  EXPECT_NEAR(double(rayleigh["optical_depth"][0]), tau, 1e-3 * tau);

  // The full earth preset adds aerosols (4.44e-6 /m x 1.2 km = 0.0053) and ozone
  // (about 0.03 at 550 nm): a clear-sky zenith transmittance of about 0.87.
  const json earth = probe_json("--altitude 0 --view-zenith 0 --wavelengths 550");
  const double t = earth["transmittance"][0];
  EXPECT_GT(t, 0.84);
  EXPECT_LT(t, std::exp(-tau));
}

TEST_F(CliProbe, ADownwardRayMeetsTheGround) {
  const json j = probe_json("--altitude 1000 --view-zenith 120 --wavelengths 450,550,650");
  expect_well_formed(j, 3);
  EXPECT_TRUE(bool(j["meets_ground"]));
  // About 2 km of air down to the ground: a high transmittance, not zero.
  EXPECT_GT(double(j["transmittance"][1]), 0.9);
  EXPECT_GT(double(j["luminance_cd_m2"]), 0.0);  // the lit ground and the air in front
}

TEST_F(CliProbe, AParamsFileIsUsed) {
  {
    std::ofstream file(dir_ + "/vacuum.json");
    file << R"({"bottom_radius_m": 6360000, "top_radius_m": 6420000})";
  }
  const json j =
      probe_json("--params " + shell_quote(dir_ + "/vacuum.json") + " --wavelengths 500,600");
  expect_well_formed(j, 2);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(double(j["optical_depth"][i]), 0.0);  // nothing to scatter or absorb
    EXPECT_EQ(double(j["radiance"][i]), 0.0);
  }
  // A scene point in a vacuum is seen as it is.
  const json scene = probe_json("--params " + shell_quote(dir_ + "/vacuum.json") +
                                " --wavelengths 500,600 --distance 3000 --scene-colour 7,8,9");
  expect_scene_keys(scene, 2);
  expect_rgb_near(rgb_of(scene["composited_srgb_linear"]), glm::dvec3(7.0, 8.0, 9.0));
}

// The parameter file's fog section reaches the probe: a GL mode gives
// fog_factor (EXP: exp(-density c), c = the distance: the probe looks along the
// camera's forward axis) and acts on the composite only; a fog medium changes
// the segment's transmittance and has no fog_factor. In a vacuum, so the closed
// forms are exact: f C + (1 - f) C_fog, and T = exp(-k d) for a constant fog.
TEST_F(CliProbe, TheFogSectionOfTheParametersIsUsed) {
  const std::string vacuum = R"("bottom_radius_m": 6360000, "top_radius_m": 6420000)";
  {
    std::ofstream file(dir_ + "/gl_fog.json");
    file << "{" << vacuum
         << R"(, "fog": {"mode": "exp", "density_per_m": 0.001, "colour": [100, 200, 300]}})";
  }
  {
    std::ofstream file(dir_ + "/medium.json");
    file << "{" << vacuum
         << R"(, "fog": {"mode": "medium", "extinction_per_m": 0.002, "albedo": 0.5,)"
         << R"( "density": {"type": "constant"}}})";
  }
  const std::string common = " --wavelengths 500,600 --view-zenith 90 --distance 700";
  const json gl = probe_json("--params " + shell_quote(dir_ + "/gl_fog.json") + common +
                             " --scene-colour 1000,1000,1000");
  ASSERT_TRUE(gl.contains("fog_factor"));
  const double f = std::exp(-0.001 * 700.0);
  EXPECT_NEAR(double(gl["fog_factor"]), f, 1e-12);
  expect_rgb_near(rgb_of(gl["composited_srgb_linear"]),
                  f * glm::dvec3(1000.0) + (1.0 - f) * glm::dvec3(100.0, 200.0, 300.0));
  EXPECT_EQ(double(gl["aerial_transmittance"][0]), 1.0);  // GL fog is not a medium
  const json medium = probe_json("--params " + shell_quote(dir_ + "/medium.json") + common);
  EXPECT_FALSE(medium.contains("fog_factor"));
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(double(medium["aerial_transmittance"][i]), std::exp(-0.002 * 700.0), 1e-9);
  }
}

TEST_F(CliProbe, ScatteringOrdersOneIsTheReferenceIntegratorExactly) {
  const std::string args = "--wavelengths 440,550,680 --view-samples 64 --shadow-samples 32";
  const CommandResult plain = probe(args);
  const CommandResult one = probe(args + " --scattering-orders 1");
  EXPECT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out, plain.out);
  EXPECT_EQ(plain.out.find("radiance_standard_error"), std::string::npos);
}

TEST_F(CliProbe, PathTracedProbeReportsItsStandardError) {
  const std::string args =
      "--wavelengths 440,550,680 --view-samples 64 --shadow-samples 32 --sun-zenith 30";
  const json single = probe_json(args);
  const json all = probe_json(args + " --scattering-orders all --samples 256 --seed 5");
  expect_well_formed(all, 3);
  ASSERT_TRUE(all.contains("radiance_standard_error"));
  ASSERT_EQ(all["radiance_standard_error"].size(), 3u);
  EXPECT_EQ(all["scattering_orders"], "all");
  EXPECT_EQ(all["samples"], 256);
  EXPECT_EQ(all["seed"], 5);
  EXPECT_EQ(all["radiance_by_order"].size(), 4u);
  // The transmittance is the reference's; multiple scattering adds light: the
  // path-traced radiance exceeds the single-scattering one by more than 4
  // standard errors at 440 nm (orders >= 2 are a quarter of it there).
  EXPECT_EQ(all["transmittance"], single["transmittance"]);
  for (size_t i = 0; i < 3; ++i) {
    const double se = all["radiance_standard_error"][i];
    EXPECT_GT(se, 0.0);
    EXPECT_LT(se, 0.2 * double(all["radiance"][i]));
  }
  EXPECT_GT(double(all["radiance"][0]),
            double(single["radiance"][0]) + 4.0 * double(all["radiance_standard_error"][0]));
  // The same seed gives the same output; another seed another one.
  EXPECT_EQ(probe(args + " --scattering-orders all --samples 256 --seed 5").out,
            probe(args + " --scattering-orders all --samples 256 --seed 5").out);
  const json other = probe_json(args + " --scattering-orders all --samples 256 --seed 6");
  EXPECT_NE(other["radiance"], all["radiance"]);
  // Orders 1..2 only: two orders reported.
  const json two = probe_json(args + " --scattering-orders 2 --samples 64");
  EXPECT_EQ(two["scattering_orders"], 2);
  EXPECT_EQ(two["radiance_by_order"].size(), 2u);
}

TEST_F(CliProbe, BadInputExitsWith2) {
  {
    std::ofstream file(dir_ + "/typo.json");
    file << R"({"bottom_radius_m": 6360000, "top_radiu_m": 6420000})";
  }
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--no-such-flag", "--no-such-flag"},
      {"--wavelengths 400,abc", "abc"},
      {"--wavelengths 700,400", "increasing"},
      {"--wavelengths 550,550", "increasing"},
      {"--wavelengths 100", "360"},
      {"--wavelengths 400,,500", "--wavelengths"},
      {"--wavelengths ''", "--wavelengths"},
      {"--preset mars", "earth"},
      {"--params " + shell_quote(dir_ + "/typo.json"), "top_radiu_m"},
      {"--view-zenith 181", "--view-zenith"},
      {"--sun-zenith abc", "--sun-zenith"},
      {"--altitude -5", "--altitude"},
      {"--distance -1", "--distance"},
      {"--distance 2e9", "--distance"},
      {"--distance abc", "--distance"},
      {"--distance nan", "--distance"},
      {"--scene-colour 1,2,3", "--distance"},
      {"--distance 10 --scene-colour 1,2", "R,G,B"},
      {"--distance 10 --scene-colour 1,2,3,4", "--scene-colour"},
      {"--distance 10 --scene-colour 1,-2,3", "--scene-colour"},
      {"--distance 10 --scene-colour a,b,c", "--scene-colour"},
      {"--distance 10 --scene-colour 1,,3", "--scene-colour"},
      {"--distance 10 --scene-colour 1,2,inf", "--scene-colour"},
      {"--distance 10 --scene-colour ''", "--scene-colour"},
      {"--scattering-orders 0", "--scattering-orders"},
      {"--scattering-orders -2", "--scattering-orders"},
      {"--scattering-orders abc", "--scattering-orders"},
      {"--scattering-orders 2.5", "--scattering-orders"},
      {"--scattering-orders all --samples 0", "--samples"},
      {"--scattering-orders all --samples 1", "--samples"},
      {"--scattering-orders all --samples -4", "--samples"},
      {"--scattering-orders all --samples x", "--samples"},
      {"--samples 16", "--scattering-orders"},
      {"--scattering-orders 1 --seed 3", "--seed"},
      {"--scattering-orders all --seed -1", "--seed"},
      {"--scattering-orders all --seed abc", "--seed"},
      {"--scattering-orders all --distance 10", "--distance"},
  };
  for (const auto& [args, message] : cases) {
    const CommandResult r = probe(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << args << "\n" << r.out;
  }
}

}  // namespace
